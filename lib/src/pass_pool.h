// A fixed set of worker threads for the full-frame threshold sweep: each threshold pass is
// independent of the others, so they can run at once and be merged in sweep order.
//
// The threads are started once and wait between sweeps; a sweep hands out job indices in
// increasing order, and the calling thread works too. Nothing is allocated per run, so a
// tracker that searches the whole frame every frame allocates nothing while it does.
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace whycomb {

class PassPool {
public:
    struct Job {
        // `worker` is 0 for the calling thread, 1..size()-1 for the pool's own.
        virtual void run(int worker, int index) = 0;

    protected:
        ~Job() = default;
    };

    explicit PassPool(int workers);
    ~PassPool();
    PassPool(const PassPool&) = delete;
    PassPool& operator=(const PassPool&) = delete;

    int size() const { return static_cast<int>(threads_.size()) + 1; }
    // Runs job.run(worker, i) for every i in [0, count), claimed in increasing order; returns
    // when all have finished.
    void run(Job& job, int count);

private:
    void loop(int worker);
    void work(int worker);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_, finished_;
    Job* job_ = nullptr;
    int count_ = 0;
    std::atomic<int> next_{0};
    int busy_ = 0;
    unsigned generation_ = 0;
    bool quit_ = false;
};

}  // namespace whycomb
