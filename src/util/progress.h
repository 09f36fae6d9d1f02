#pragma once
// A one-line progress bar on stderr for long runs. Thread-safe Tick(); silent
// when stderr is not a terminal unless `force` is set (then it prints at most
// every 10%).
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace grasptune {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled = true);
  ~ProgressBar();
  void Tick(long n = 1);
  void Finish();

 private:
  void Draw(long done, bool final);
  std::string label_;
  long total_;
  bool enabled_, tty_;
  std::atomic<long> done_{0};
  std::mutex mu_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = -1;
  bool finished_ = false;
};

// Wall-clock seconds since construction.
class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace grasptune
