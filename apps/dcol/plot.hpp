// PNG plots of a trajectory table (trajectory.csv) made by gnuplot: one image per column group
// (states.png, controls.png, path.png, ...), a panel per column, a curve per phase.
//
// The gnuplot script is kept beside the images (plots.gp) so the plots can be remade or edited by
// hand. The program is $DCOL_GNUPLOT when set, else `gnuplot` on the PATH; the pngcairo terminal
// is used when gnuplot has it, else png.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dcol::cli {

struct PlotRequest {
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

// Never throws for a missing or failing gnuplot: the outcome says what happened.
PlotOutcome make_plots(const PlotRequest& request);

}  // namespace dcol::cli
