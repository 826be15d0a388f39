// conformance/runner/parallel.hpp — a minimal chunked parallel-for over std::thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace rayproof::conformance {

/// Calls fn(begin, end, worker) over [0, n) in chunks on `threads` workers (worker in
/// [0, threads)). Exceptions from a worker are rethrown in the caller.
template <class Fn>
void parallel_for(std::size_t n, int threads, Fn fn, std::size_t chunk = 256)
{
    threads = std::max(1, threads);
    if (threads == 1 || n <= chunk) {
        if (n > 0) fn(std::size_t(0), n, 0);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w)
        pool.emplace_back([&, w] {
            try {
                for (;;) {
                    const std::size_t b = next.fetch_add(chunk);
                    if (b >= n) break;
                    fn(b, std::min(n, b + chunk), w);
                }
            } catch (...) {
                errors[static_cast<std::size_t>(w)] = std::current_exception();
            }
        });
    for (auto& t : pool) t.join();
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

} // namespace rayproof::conformance
