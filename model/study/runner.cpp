// The case runner; the contract is in runner.h. Workers take case indices from one atomic
// counter; the lock guards only the "finished" bookkeeping, so jobs never wait on each other
// while a case runs.
#include "model/study/runner.h"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace heavelab::study {

unsigned resolveJobs(unsigned jobs, std::size_t count) {
    unsigned n = jobs != 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::min<std::size_t>(n, std::max<std::size_t>(count, 1)));
}

namespace {

bool cancelled(const RunControl& c) {
    return c.cancel != nullptr && c.cancel->load(std::memory_order_relaxed);
}

// jobs == 1: everything on the calling thread, no thread and no lock.
RunSummary runInline(std::size_t count, const RunControl& control,
                     const std::function<void(std::size_t)>& runCase,
                     const std::function<void(std::size_t)>& deliver) {
    RunSummary s{count, 0, false};
    for (std::size_t i = 0; i < count; ++i) {
        if (cancelled(control)) {
            s.cancelled = true;
            break;
        }
        runCase(i);
        ++s.finished;
        if (control.progress) control.progress({s.finished, count, i});
        if (deliver) deliver(i);
    }
    return s;
}

}  // namespace

RunSummary runCases(std::size_t count, const RunControl& control,
                    const std::function<void(std::size_t)>& runCase,
                    const std::function<void(std::size_t)>& deliver) {
    const unsigned jobs = resolveJobs(control.jobs, count);
    if (jobs <= 1) return runInline(count, control, runCase, deliver);

    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};  // an exception somewhere: no new case starts
    std::mutex mutex;
    std::condition_variable cv;
    // guarded by mutex:
    std::vector<char> finished(count, 0);
    std::size_t done = 0;
    unsigned running = jobs;  // workers not yet returned
    std::exception_ptr failure;

    auto work = [&] {
        for (;;) {
            if (stop.load(std::memory_order_relaxed) || cancelled(control)) break;
            const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count) break;
            try {
                runCase(i);
                std::lock_guard lock(mutex);
                finished[i] = 1;
                ++done;
                if (control.progress) control.progress({done, count, i});
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!failure) failure = std::current_exception();
                stop = true;
            }
            cv.notify_one();
        }
        {
            std::lock_guard lock(mutex);
            --running;
        }
        cv.notify_one();
    };

    std::size_t delivered = 0;  // cases [0, delivered) handed to deliver
    std::exception_ptr deliverFailure;
    {
        std::vector<std::jthread> workers;
        workers.reserve(jobs);
        for (unsigned w = 0; w < jobs; ++w) workers.emplace_back(work);
        std::unique_lock lock(mutex);
        for (;;) {
            cv.wait(lock, [&] {
                return running == 0 || (delivered < count && finished[delivered] != 0);
            });
            std::size_t ready = delivered;
            while (ready < count && finished[ready] != 0) ++ready;
            if (ready == delivered && running == 0) break;
            lock.unlock();
            try {
                // outside the lock: deliver may write files while the jobs go on
                for (; delivered < ready; ++delivered)
                    if (deliver) deliver(delivered);
            } catch (...) {
                deliverFailure = std::current_exception();
                stop = true;
            }
            lock.lock();
            if (deliverFailure) break;
        }
        lock.unlock();
    }  // jthreads joined here
    if (deliverFailure) std::rethrow_exception(deliverFailure);
    if (failure) std::rethrow_exception(failure);

    RunSummary s{count, done, done < count};
    // after a cancel: the finished cases beyond the first gap, still in case order
    if (deliver)
        for (std::size_t i = delivered; i < count; ++i)
            if (finished[i] != 0) deliver(i);
    return s;
}

}  // namespace heavelab::study
