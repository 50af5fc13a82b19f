// The encoders' threads: how many to use, and one job loop run on all of them at once. The
// loop owns nothing but the threads: each caller's work pulls its jobs from a counter it shares
// and keeps its own buffers, so the bytes made never depend on how many threads ran.
#pragma once

#include <functional>

namespace phong {

// Workers to encode with: the given count, or one per core for 0. The bytes never depend on it.
int encoder_threads(int requested);

// Runs work() on `count` threads at once, this one among them, and returns when every one has
// returned. When the system has no more threads to give, the ones started share the jobs.
void run_on_workers(int count, const std::function<void()>& work);

}  // namespace phong
