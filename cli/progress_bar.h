// A progress line on stderr for long runs (loci physics simulate, evaluate): a bar, the
// count done, the rate and the time left. On a terminal it is redrawn in place; on
// anything else (a log file, a test) one line is written per tenth of the work, so
// logs stay short. A run resumed part-way (simulate --resume) calls startAt() first:
// the bar counts on from there and the rate counts only the work of this run.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "engine/base/stopwatch.h"

namespace loci::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total, std::string unit)
      : label_(std::move(label)), unit_(std::move(unit)), total_(total), tty_(isatty(fileno(stderr)) != 0) {}

  // Work done before this run: said once ("resumed at"), left out of the rate.
  void startAt(std::size_t done) {
    start_ = done;
    shownTenth_ = total_ ? 10 * done / total_ : 0;
    if (done == 0 || total_ == 0) return;
    std::cerr << label_ << ": resumed at " << done << "/" << total_ << " " << unit_ << "\n";
  }

  void update(std::size_t done) {
    if (total_ == 0) return;
    const std::size_t tenth = 10 * done / total_;
    if (!tty_ && tenth == shownTenth_ && done < total_) return;
    shownTenth_ = tenth;
    const double s = clock_.seconds(), rate = s > 0 ? static_cast<double>(done - start_) / s : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / total_);
    std::ostringstream line;
    line << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << done << "/"
         << total_ << " " << unit_;
    char tail[64];
    std::snprintf(tail, sizeof tail, ", %.2f/s, %.0f s left", rate, left);
    line << tail;
    if (tty_) std::cerr << "\r" << line.str() << (done >= total_ ? "\n" : "") << std::flush;
    else std::cerr << line.str() << "\n";
  }

 private:
  std::string label_, unit_;
  std::size_t total_;
  bool tty_;
  std::size_t shownTenth_ = 0, start_ = 0;
  Stopwatch clock_;
};

}  // namespace loci::cli
