#include "dcol/linalg/kkt_forecast.hpp"

namespace dcol::linalg {
namespace {

thread_local KktForecast* posted = nullptr;

}  // namespace

KktForecast* current_kkt_forecast() {
  return posted;
}

KktForecastScope::KktForecastScope(KktForecast* forecast) : previous_(posted) {
  posted = forecast;
}

KktForecastScope::~KktForecastScope() {
  posted = previous_;
}

}  // namespace dcol::linalg
