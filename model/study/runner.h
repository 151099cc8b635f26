// The case runner of sweeps and operability studies: cases 0..count-1 run on `jobs` threads,
// results are handed back in case order, so a table is the same for any job count.
//
// No equations: scheduling only. Each case owns its Simulation (docs/model.md, "Threading"); the
// runner shares nothing between running cases but an atomic "next case" counter, and takes its
// one mutex only to record that a case finished (never while a case runs), so jobs do not
// serialise. Cancel is polled before each case: a running case finishes, no new one starts.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace heavelab::study {

// One finished case, as reported to RunControl::progress.
struct Progress {
    std::size_t done = 0;   // cases finished so far, this one included (1..total, increasing)
    std::size_t total = 0;  // cases of this run
    std::size_t index = 0;  // which case (0-based, in [0, total)) just finished
};

struct RunControl {
    // Worker threads; 0 = std::thread::hardware_concurrency(). Never more than the case count.
    unsigned jobs = 0;
    // Called once per finished case, on the job thread that ran it (with jobs = 1: the calling
    // thread), under the runner's lock: never two calls at once, `done` strictly increasing,
    // and for case i always before deliver(i). Keep it short (post to a GUI thread, print a
    // line): other jobs wait for it only when they finish at that moment. May be empty.
    std::function<void(const Progress&)> progress;
    // When it becomes true, no further case starts; the cases running finish. May be null.
    const std::atomic<bool>* cancel = nullptr;
};

struct RunSummary {
    std::size_t total = 0;     // cases asked for
    std::size_t finished = 0;  // cases that ran to the end (== total unless cancelled)
    bool cancelled = false;    // the cancel flag stopped the run before every case had started
};

// The job count runCases uses for `jobs` (0 = all cores) and `count` cases: in [1, count]
// (1 when count is 0).
unsigned resolveJobs(unsigned jobs, std::size_t count);

// Runs runCase(i) for every i in [0, count): concurrently on resolveJobs() threads (jobs == 1:
// on the calling thread, no thread is started). runCase(i) must not throw (a case's failure is
// data: put it in its result) and may only write state of case i; if it throws anyway, the run
// stops and the exception is rethrown here after every job thread has been joined.
// deliver(i) (may be empty) is called on the calling thread, in increasing i, exactly once for
// each case that finished, as soon as case i and every case before it have finished (so a CSV
// can be written row by row while later cases run). After a cancel, the finished cases past the
// first unfinished one are delivered at the end, still in increasing i. An exception from
// deliver stops the run (running cases finish, are joined) and propagates.
RunSummary runCases(std::size_t count, const RunControl& control,
                    const std::function<void(std::size_t)>& runCase,
                    const std::function<void(std::size_t)>& deliver = {});

}  // namespace heavelab::study
