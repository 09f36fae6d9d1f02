#include "util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace grasptune {

ProgressBar::ProgressBar(std::string label, long total, bool enabled)
    : label_(std::move(label)), total_(total > 0 ? total : 1), enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::Tick(long n) {
  long done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  if (tty_) {
    if (now - last_ < std::chrono::milliseconds(100) && done < total_) return;
  } else {
    int decile = static_cast<int>(10 * done / total_);
    if (decile == last_decile_) return;
    last_decile_ = decile;
  }
  last_ = now;
  Draw(done, false);
}

void ProgressBar::Finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!enabled_ || finished_) return;
  finished_ = true;
  if (tty_) {
    Draw(done_.load(), true);
    std::fputc('\n', stderr);
  }
}

void ProgressBar::Draw(long done, bool) {
  double frac = std::min(1.0, double(done) / double(total_));
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double eta = frac > 0 ? secs * (1 - frac) / frac : 0;
  constexpr int kWidth = 30;
  int fill = static_cast<int>(frac * kWidth);
  std::string bar(fill, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "%s%-18s [%s] %5.1f%% %ld/%ld  %.1fs  eta %.1fs%s", tty_ ? "\r" : "",
               label_.c_str(), bar.c_str(), 100 * frac, done, total_, secs, eta, tty_ ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace grasptune
