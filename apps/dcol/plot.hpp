// Plots of a trajectory table (trajectory.csv): one image per column group (states, controls,
// path, costates, hamiltonian), a panel per column, a curve per phase.
//
// SVG (the default) is written by dcol itself (svg_plot.hpp). PNG is made by gnuplot, whose script
// is kept beside the images (plots.gp) so the plots can be remade or edited by hand; the program
// is $DCOL_GNUPLOT when set, else `gnuplot` on the PATH, with its pngcairo terminal when it has
// it, else png.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dcol::cli {

enum class PlotFormat { kSvg, kPng };
// "svg" or "png"; anything else throws InputError naming `where`.
PlotFormat parse_plot_format(const std::string& text, const std::string& where);
// The format a command line asks for (`given`), else the file's (already checked when parsed).
PlotFormat chosen_plot_format(const std::optional<std::string>& given,
                              const std::string& from_file);

struct PlotRequest {
  PlotFormat format = PlotFormat::kSvg;
  std::string folder;  // where the images and the script go
  std::string csv;     // the trajectory table
  std::string title;   // shown above each image
  // Group name -> its columns in the table; groups without columns are skipped.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
};

struct PlotOutcome {
  bool gnuplot_found = false;
  bool ok = false;                 // every image was written
  std::vector<std::string> files;  // the images written
  std::string message;             // why not, when !ok
};

// Never throws for a missing or failing gnuplot or an unreadable table: the outcome says what
// happened.
PlotOutcome make_plots(const PlotRequest& request);

// The same in two steps: start_plots writes the script and starts gnuplot without waiting for it
// (outcome already final when there is nothing to run, as for SVG), finish_plots waits and checks
// the images.
struct PendingPlots {
  std::string folder;
  bool running = false;
  int pid = -1;
  std::string log, script;
  std::vector<std::string> files;
  PlotOutcome outcome;
};
PendingPlots start_plots(const PlotRequest& request);
PlotOutcome finish_plots(PendingPlots& pending);

// Plots that render while the caller goes on (a sweep's next member solves), at most `capacity`
// gnuplot processes at a time; adding to a full queue first waits for the oldest. Failures are
// returned as they are found; the destructor waits for whatever is left.
class PlotQueue {
 public:
  struct Failure {
    std::string folder;
    std::string message;
  };
  explicit PlotQueue(int capacity) : capacity_(capacity < 1 ? 1 : capacity) {}
  ~PlotQueue();
  PlotQueue(const PlotQueue&) = delete;
  PlotQueue& operator=(const PlotQueue&) = delete;
  std::vector<Failure> add(PendingPlots pending);
  std::vector<Failure> finish_all();

 private:
  void finish_front(std::vector<Failure>& failures);
  int capacity_;
  std::deque<PendingPlots> pending_;
};

}  // namespace dcol::cli
