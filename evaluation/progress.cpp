#include "evaluation/progress.hpp"

#include <fmt/format.h>

namespace sc::evaluation {

Progress::Progress(std::FILE* out, bool terminal, size_t total) : out_(out), terminal_(terminal), total_(total) {}

void Progress::resumed(size_t count) {
  done_ += count;
  if (count == 0) return;
  if (terminal_)
    redraw();
  else
    fmt::print(out_, "resuming: {} of {} problems already finished\n", count, total_);
}

void Progress::start(const std::string& problem) {
  problem_ = problem;
  pipeline_.clear();
  problem_start_ = std::chrono::steady_clock::now();
  if (terminal_) redraw();
}

void Progress::pipeline(const std::string& name) {
  pipeline_ = name;
  if (terminal_) redraw();
}

void Progress::finish(const std::string& problem, const std::string& summary) {
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - problem_start_).count();
  ++done_;
  ++timed_;
  timed_seconds_ += seconds;
  problem_.clear();
  pipeline_.clear();
  if (terminal_) {
    redraw();
    return;
  }
  fmt::print(out_, "[{}/{}] {}: {} ({:.1f} s, ETA {})\n", done_, total_, problem, summary, seconds, eta_text());
  std::fflush(out_);
}

void Progress::close() {
  if (terminal_ && total_ > 0) fmt::print(out_, "\n");
  std::fflush(out_);
}

std::string Progress::clock_text(double seconds) {
  auto total = static_cast<long long>(seconds + 0.5);
  if (total >= 3600) return fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{}:{:02}", total / 60, total % 60);
}

std::string Progress::bar_text(size_t done, size_t total, size_t width) {
  size_t filled = total == 0 ? width : done * width / total;
  return "[" + std::string(filled, '#') + std::string(width - filled, '-') + "]";
}

std::string Progress::eta_text() const {
  if (done_ >= total_) return "0:00";
  if (timed_ == 0) return "?";
  return clock_text(timed_seconds_ / static_cast<double>(timed_) * static_cast<double>(total_ - done_));
}

void Progress::redraw() {
  std::string current = problem_.empty() ? std::string() : " " + problem_;
  if (!pipeline_.empty()) current += " (" + pipeline_ + ")";
  // \r and "erase to end of line": the line is redrawn in place.
  fmt::print(out_, "\r\033[K{} {}/{}{}  ETA {}", bar_text(done_, total_, 30), done_, total_, current, eta_text());
  std::fflush(out_);
}

}  // namespace sc::evaluation
