#pragma once
// The plots of `bench report` (gnuplot): per view, one panel per group, one line per method with
// its 95 % band, of IQM success against the number of demonstrations and of the performance
// profile. Record text reaches the gnuplot scripts only as quoted strings.

#include "bench/report/report_data.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mb::bench {

/// The plots made, as file stems in the report folder (each has a .png and an .svg).
struct PlotSection {
  std::vector<std::string> demo_images, profile_images;
  std::string note;  ///< why no plot was made (empty when gnuplot ran)
};

/// Writes the plots into `out` (their data and scripts into out/plot_data). Without a working
/// gnuplot it writes nothing, warns on stderr and says so in the note; a gnuplot that fails on a
/// script is an error naming the script.
PlotSection writePlots(const std::filesystem::path& out, const ReportData& data, const ReportStatistics& stats);

}  // namespace mb::bench
