// Runs independent jobs on the machine's hardware threads: the user waits for
// the whole process, and decoding or filtering several textures one after the
// other leaves all but one core idle.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace vkphong {

// Calls job(i) for every i in [0, count), at most hardware_concurrency() at a
// time. Returns one exception_ptr per index (null where job(i) returned), so the
// caller reports failures in index order, as a sequential loop would have.
template <typename Job>
std::vector<std::exception_ptr> parallel_for(size_t count, const Job& job) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    for (size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const size_t threads = std::min<size_t>(count, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (and this one) do the rest
    }
  }
  worker();  // this thread works too
  for (std::thread& t : pool) t.join();
  return errors;
}

}  // namespace vkphong
