// The MPI study cluster: rank 0 hands out case indices on request and gathers the results (MPI's C API only).
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1  // the C functions only
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "study_cluster.hpp"

namespace ff::app {

namespace {

constexpr int kResultTag = 1;  // rank -> 0: int64 case index (-1: none yet) then the result's bytes; asks for the next
constexpr int kIndexTag = 2;   // 0 -> rank: int64 index of its next case, -1: no more

// Waits for a request by polling (MPI's blocking calls spin: an idle rank would take a core from a busy one).
void wait_for(MPI_Request& request) {
  int flag = 0;
  for (;;) {
    MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

[[noreturn]] void abort_job(int rank, const char* what) {
  std::fprintf(stderr, "featherfold study: rank %d: %s\n", rank, what);
  MPI_Abort(MPI_COMM_WORLD, 6);
  std::abort();
}

class MpiCluster final : public StudyCluster {
 public:
  MpiCluster() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_FUNNELED) abort_job(rank_, "the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
  }
  ~MpiCluster() override { MPI_Finalize(); }
  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string describe(std::size_t) const override {
    return fmt::format("{} MPI rank(s), one case at a time each", size_);
  }

  void farm(const std::vector<std::size_t>& todo, const std::function<std::string(std::size_t)>& work,
            const std::function<void(std::size_t, const std::string&, int)>& done) override {
    if (rank_ == 0)
      serve(todo, work, done);
    else
      ask(work);
  }

 private:
  // Rank 0: a thread of its own runs cases too; this thread answers the other ranks' requests.
  void serve(const std::vector<std::size_t>& todo, const std::function<std::string(std::size_t)>& work,
             const std::function<void(std::size_t, const std::string&, int)>& done) {
    std::mutex take_mutex, done_mutex;
    std::size_t next = 0;
    const auto take = [&]() -> std::int64_t {
      const std::lock_guard<std::mutex> guard(take_mutex);
      return next < todo.size() ? static_cast<std::int64_t>(todo[next++]) : -1;
    };
    std::exception_ptr local_error;
    std::thread local([&] {
      try {
        for (std::int64_t i = take(); i >= 0; i = take()) {
          const auto result = work(static_cast<std::size_t>(i));
          const std::lock_guard<std::mutex> guard(done_mutex);
          done(static_cast<std::size_t>(i), result, 0);
        }
      } catch (...) {
        local_error = std::current_exception();
      }
    });
    try {
      std::vector<char> buffer;
      for (int stopped = 0; stopped < size_ - 1;) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &flag, &status);
        if (!flag) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          continue;
        }
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        buffer.resize(static_cast<std::size_t>(count));
        MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::int64_t index = -1;
        if (count < static_cast<int>(sizeof index)) abort_job(rank_, "a short message from another rank");
        std::memcpy(&index, buffer.data(), sizeof index);
        if (index >= 0) {
          const std::lock_guard<std::mutex> guard(done_mutex);
          done(static_cast<std::size_t>(index), std::string(buffer.begin() + sizeof index, buffer.end()), status.MPI_SOURCE);
        }
        std::int64_t reply = take();
        MPI_Request request;
        MPI_Isend(&reply, 1, MPI_INT64_T, status.MPI_SOURCE, kIndexTag, MPI_COMM_WORLD, &request);
        wait_for(request);
        if (reply < 0) ++stopped;
      }
    } catch (const std::exception& e) {
      abort_job(rank_, e.what());  // the other ranks would wait for rank 0 for ever
    }
    local.join();
    if (local_error) std::rethrow_exception(local_error);
  }

  // The other ranks: ask for a case, run it, send its result with the next request.
  void ask(const std::function<std::string(std::size_t)>& work) const {
    std::int64_t index = -1;
    std::string result;
    for (;;) {
      std::vector<char> message(sizeof index + result.size());
      std::memcpy(message.data(), &index, sizeof index);
      std::memcpy(message.data() + sizeof index, result.data(), result.size());
      MPI_Request request;
      MPI_Isend(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kResultTag, MPI_COMM_WORLD, &request);
      wait_for(request);
      MPI_Irecv(&index, 1, MPI_INT64_T, 0, kIndexTag, MPI_COMM_WORLD, &request);
      wait_for(request);
      if (index < 0) return;
      try {
        result = work(static_cast<std::size_t>(index));
      } catch (const std::exception& e) {
        abort_job(rank_, e.what());
      }
    }
  }

  int rank_ = 0;
  int size_ = 1;
};

std::unique_ptr<StudyCluster> make_mpi_cluster() {
  if (!started_by_mpirun()) return nullptr;  // a plain run: no MPI_Init (no start-up cost, no MPI processes)
  return std::make_unique<MpiCluster>();
}

[[maybe_unused]] const bool registered = register_mpi_study_cluster(&make_mpi_cluster);

}  // namespace

}  // namespace ff::app
