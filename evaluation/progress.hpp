#pragma once
// Progress of a campaign on stderr. On a terminal: one line redrawn in place, a bar with the
// problems done, the current problem and pipeline, and an ETA from the mean time of the
// problems planned so far. Elsewhere (a log file, a job runner): one plain line per finished
// problem, so logs stay readable.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace sc::evaluation {

class Progress {
 public:
  // `total`: problems of this run (its shard); `terminal`: redraw in place.
  Progress(std::FILE* out, bool terminal, size_t total);
  // Problems found finished in the output folder (resume): counted as done, not timed.
  void resumed(size_t count);
  void start(const std::string& problem);
  void pipeline(const std::string& name);
  // `summary`: one short line about the problem's outcome, e.g. "6 pipelines, 5 plans".
  void finish(const std::string& problem, const std::string& summary);
  void close();

  // "1:05" for 65 seconds, "1:02:03" past an hour.
  static std::string clock_text(double seconds);
  // "[#####-----]" with `width` cells, done/total of them filled.
  static std::string bar_text(size_t done, size_t total, size_t width);

 private:
  void redraw();
  [[nodiscard]] std::string eta_text() const;

  std::FILE* out_;
  bool terminal_;
  size_t total_;
  size_t done_ = 0;
  size_t timed_ = 0;  // problems planned (not resumed) in this run
  double timed_seconds_ = 0;
  std::string problem_;
  std::string pipeline_;
  std::chrono::steady_clock::time_point problem_start_;
};

}  // namespace sc::evaluation
