// What an interior-point solver knows about the next KKT system it will factorise, so that the
// KKT solver can factorise that one on another thread while it factorises the current one.
//
// Ipopt corrects the inertia of a Newton system by shifting the diagonal of its primal rows (the
// variables' and the slacks') by delta. Each iteration it factorises first with delta = 0; when
// the inertia is wrong (a Hessian not convex on the constraints' null space: most iterations of
// the shuttle problems) it factorises again with delta = max(delta_min, decrease * delta_last),
// delta_last being the shift of the last iteration that needed one. So the second system of an
// iteration is known as soon as its first arrives. The solver posts a forecast for the thread it
// runs on (KktForecastScope); dcol's Pardiso entry points (linalg/pardiso_interface.cpp) read it.
// A request that is the predicted system gets the factorisation of the prediction's values, made
// ahead or not, so that results do not depend on which thread was free.
#pragma once

#include <algorithm>

namespace dcol {
class ThreadPool;
}

namespace dcol::linalg {

// What factorising ahead did: systems predicted, requests that were a predicted system (their
// factorisation is the prediction's), and predictions factorised ahead, on another thread, before
// the request (this one depends on timing).
struct KktForecastCounts {
  long predicted = 0;
  long used = 0;
  long factorised_ahead = 0;
};

struct KktForecast {
  int system_size = 0;              // rows of the systems the forecast is about
  int shifted_rows = 0;             // the shift applies to the diagonal of rows [0, shifted_rows)
  double decrease = 1.0 / 3.0;      // Ipopt's perturb_dec_fact
  double min_shift = 1e-20;         // Ipopt's min_hessian_perturbation
  long iteration = 0;               // the solver's iterations reported so far
  double last_iteration_shift = 0;  // the shift of the last iteration, 0 when it needed none
  ThreadPool* pool = nullptr;       // where the next system may be factorised (null: not ahead)

  KktForecastCounts counts;

  // The shift of the iteration's second system, when the last iteration needed one.
  double next_shift() const { return std::max(min_shift, last_iteration_shift * decrease); }
};

// The forecast posted for the calling thread, or null.
KktForecast* current_kkt_forecast();

// Posts `forecast` for the calling thread while it lives; the previous one again afterwards.
class KktForecastScope {
 public:
  explicit KktForecastScope(KktForecast* forecast);
  ~KktForecastScope();
  KktForecastScope(const KktForecastScope&) = delete;
  KktForecastScope& operator=(const KktForecastScope&) = delete;

 private:
  KktForecast* previous_;
};

}  // namespace dcol::linalg
