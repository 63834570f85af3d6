#include "app/distributed.hpp"


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifdef QUENCH_WITH_MPI
#include <mpi.h>
#endif

namespace quench::app::distributed {

namespace {

unsigned local_threads(unsigned threads) {
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

#ifdef QUENCH_WITH_MPI
bool started = false;  // whether init() called MPI_Init
int world_rank = 0, world_size = 1;

constexpr int tag_request = 1101;  // worker -> 0: results of its last chunk, and a request for more
constexpr int tag_work = 1102;     // 0 -> worker: the next chunk of item indices (empty: no more)

// Worker results: [k][index × k][length × k][bytes...], all counts as uint64.
std::string pack(const std::vector<std::uint64_t>& index, const std::vector<std::string>& result) {
  std::string out;
  const auto put = [&](std::uint64_t x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
  put(index.size());
  for (auto i : index) put(i);
  for (const auto& r : result) put(r.size());
  for (const auto& r : result) out += r;
  return out;
}

// Stores the packed results in `results`; returns how many there were.
std::size_t unpack(const std::string& in, std::vector<std::string>& results) {
  std::size_t at = 0;
  const auto get = [&] {
    std::uint64_t x = 0;
    if (in.size() - at < sizeof x) throw std::runtime_error("MPI: truncated result message");
    std::memcpy(&x, in.data() + at, sizeof x);
    at += sizeof x;
    return x;
  };
  const std::size_t k = get();
  std::vector<std::uint64_t> index(k), length(k);
  for (auto& i : index) i = get();
  for (auto& l : length) l = get();
  for (std::size_t j = 0; j < k; ++j) {
    if (index[j] >= results.size() || in.size() - at < length[j]) throw std::runtime_error("MPI: bad result message");
    results[index[j]].assign(in, at, length[j]);
    at += length[j];
  }
  return k;
}

std::string receive(int source, int tag, int* from = nullptr) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string buffer(static_cast<std::size_t>(count), '\0');
  MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (from) *from = status.MPI_SOURCE;
  return buffer;
}

void send(const std::string& bytes, int dest, int tag) {
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("MPI: message over 2 GB");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

void broadcast(std::string& buffer) {  // from rank 0, in pieces below MPI's int count
  std::uint64_t size = buffer.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  buffer.resize(size);
  constexpr std::size_t piece = std::size_t{1} << 30;
  for (std::size_t at = 0; at < size; at += piece)
    MPI_Bcast(buffer.data() + at, static_cast<int>(std::min(piece, size - at)), MPI_BYTE, 0, MPI_COMM_WORLD);
}

using Task = std::function<std::string(std::size_t)>;
using Progress = std::function<void(std::size_t, std::size_t)>;

// Rank 0: its threads take items from the shared counter while this thread answers the
// workers' requests with chunks from the same counter, and reports the count done by all.
void run_root(std::vector<std::string>& results, const Task& task, unsigned threads, const Progress& progress) {
  const std::size_t n = results.size();
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t i; !failed && (i = next.fetch_add(1)) < n;) {
        try {
          results[i] = task(i);
        } catch (...) {
          if (!failed.exchange(true)) failure = std::current_exception();
        }
        ++done;
      }
    });
  const auto stop = [&] {
    failed = true;
    for (auto& th : pool) th.join();
  };
  int active = world_size - 1;
  auto last_report = std::chrono::steady_clock::now();
  try {
    while (active > 0 || done.load() < n) {
      if (failed) break;
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag_request, MPI_COMM_WORLD, &waiting, &status);
      if (waiting) {
        int from = 0;
        done += unpack(receive(status.MPI_SOURCE, tag_request, &from), results);
        std::vector<std::uint64_t> chunk;
        for (unsigned k = 0; k < threads; ++k) {
          const std::size_t i = next.fetch_add(1);
          if (i >= n) break;
          chunk.push_back(i);
        }
        send(std::string(reinterpret_cast<const char*>(chunk.data()), chunk.size() * sizeof(std::uint64_t)), from, tag_work);
        if (chunk.empty()) --active;
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      if (progress && std::chrono::steady_clock::now() - last_report > std::chrono::milliseconds(100)) {
        last_report = std::chrono::steady_clock::now();
        progress(done.load(), n);  // may throw (an interrupt): the caller aborts all ranks
      }
    }
  } catch (...) {
    stop();
    throw;
  }
  stop();
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(n, n);
}

// Ranks > 0: ask for chunks until there are none, running each on this rank's threads.
void run_worker(std::size_t n, const Task& task, unsigned threads, const Progress& progress) {
  std::string finished = pack({}, {});
  std::size_t mine = 0;
  for (;;) {
    send(finished, 0, tag_request);
    const std::string reply = receive(0, tag_work);
    std::vector<std::uint64_t> chunk(reply.size() / sizeof(std::uint64_t));
    std::memcpy(chunk.data(), reply.data(), chunk.size() * sizeof(std::uint64_t));
    if (chunk.empty()) return;
    std::vector<std::string> out(chunk.size());
    ParallelOptions local;
    local.threads = threads;
    parallel_for(chunk.size(), [&](std::size_t j) { out[j] = task(chunk[j]); }, local);
    finished = pack(chunk, out);
    mine += chunk.size();
    if (progress) progress(mine, n);  // this rank draws nothing, but an interrupt is noticed here
  }
}

std::vector<std::string> run_items(std::size_t n, const Task& task, unsigned threads, const Progress& progress) {
  std::vector<std::string> results(n);
  const unsigned t = local_threads(threads);
  if (world_rank == 0) run_root(results, task, t, progress);
  else run_worker(n, task, t, progress);
  // Everyone gets everything: [length × n][bytes...].
  std::string all;
  if (world_rank == 0) {
    for (const auto& r : results) {
      const std::uint64_t l = r.size();
      all.append(reinterpret_cast<const char*>(&l), sizeof l);
    }
    for (const auto& r : results) all += r;
  }
  broadcast(all);
  if (world_rank != 0) {
    std::size_t at = n * sizeof(std::uint64_t);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t l = 0;
      std::memcpy(&l, all.data() + i * sizeof l, sizeof l);
      results[i].assign(all, at, l);
      at += l;
    }
  }
  return results;
}

bool under_mpi_launcher() {  // OpenMPI's mpirun, PMIx (srun --mpi=pmix), PMI-1/2 (srun)
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

}  // namespace

void init(int& argc, char**& argv) {
#ifdef QUENCH_WITH_MPI
  if (!under_mpi_launcher()) return;
  int provided = 0;
  // Only the thread that called init talks to MPI; the others only compute. The PMPI_ names:
  // Ipopt's sequential MUMPS exports stub MPI_Init, MPI_Comm_rank and MPI_Finalize (rank 0 on
  // every rank) that shadow libmpi's; the profiling names reach the real ones.
  PMPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
  PMPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  PMPI_Comm_size(MPI_COMM_WORLD, &world_size);
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#ifdef QUENCH_WITH_MPI
  if (started) PMPI_Finalize();
  started = false;
#endif
}

int rank() {
#ifdef QUENCH_WITH_MPI
  return world_rank;
#else
  return 0;
#endif
}

int size() {
#ifdef QUENCH_WITH_MPI
  return world_size;
#else
  return 1;
#endif
}

void abort(int code) {
#ifdef QUENCH_WITH_MPI
  if (started && world_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

int agree(int code) {
#ifdef QUENCH_WITH_MPI
  if (started && world_size > 1) MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return code;
}

Distributor distributor() {
#ifdef QUENCH_WITH_MPI
  if (world_size > 1) return run_items;
#endif
  return {};
}

ParallelOptions parallel_options() {
  ParallelOptions o;
  o.distribute = distributor();
  if (o.distribute)
    if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) {
      const unsigned ranks = static_cast<unsigned>(std::max(1, std::atoi(local)));
      o.threads = std::max(1u, local_threads(0) / ranks);
    }
  return o;
}

}  // namespace quench::app::distributed
