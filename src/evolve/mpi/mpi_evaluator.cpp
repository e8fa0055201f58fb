#include "evolve/mpi/mpi_evaluator.h"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "evolve/thread_pool_evaluator.h"

namespace flyer {
namespace {

enum Tag : int { kHello = 1, kWork = 2, kResults = 3, kStop = 4 };

using Clock = std::chrono::steady_clock;

void check(int code, const std::string& what) {
  if (code != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int n = 0;
    MPI_Error_string(code, text, &n);
    throw std::runtime_error("MPI: " + what + ": " + std::string(text, n));
  }
}

void send(const std::string& text, int to, int tag) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD),
        "cannot send to rank " + std::to_string(to));
}

std::string receive(int from, int tag, MPI_Status* status_out = nullptr) {
  MPI_Status status;
  check(MPI_Probe(from, tag, MPI_COMM_WORLD, &status),
        "lost contact with rank " + std::to_string(from));
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  check(MPI_Recv(text.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "lost contact with rank " + std::to_string(status.MPI_SOURCE));
  if (status_out != nullptr) *status_out = status;
  return text;
}

// A send that gives up after `timeout` seconds: a message above the eager limit (a few KB)
// waits for its receiver to match it, so a stopped worker would hang a plain MPI_Send.
void send_within(const std::string& text, int to, int tag, double timeout) {
  // The buffer must outlive a send that never completes: MPI may still read it while the
  // run aborts, so a timed-out message is left allocated.
  auto* buffer = new std::string(text);
  MPI_Request request;
  check(MPI_Isend(buffer->data(), static_cast<int>(buffer->size()), MPI_CHAR, to, tag,
                  MPI_COMM_WORLD, &request),
        "cannot send to rank " + std::to_string(to));
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  for (int spin = 0;; spin = std::min(spin + 1, 1001)) {
    int done = 0;
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE),
          "cannot send to rank " + std::to_string(to));
    if (done) break;
    if (Clock::now() > deadline) {
      throw std::runtime_error("MPI: rank " + std::to_string(to) + " took no work for " +
                               std::to_string(int(timeout)) + " s (a worker was lost?)");
    }
    if (spin > 1000) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  delete buffer;
}

// Waits for a message with `tag` from anyone, for at most `timeout` seconds without news:
// a worker that vanished without MPI noticing must not hang the run.
bool wait_for(int tag, double timeout, MPI_Status& status) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  for (int spin = 0;; ++spin) {
    int ready = 0;
    check(MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &ready, &status), "probe failed");
    if (ready) return true;
    if (Clock::now() > deadline) return false;
    if (spin > 1000) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

// A worker's wait for the master: OpenMPI's blocking probe spins on the core, which on a
// shared or oversubscribed node takes it from the master and the other workers.
MPI_Status wait_for_master() {
  MPI_Status status;
  for (int spin = 0;; spin = std::min(spin + 1, 101)) {  // capped: a long wait must not overflow
    int ready = 0;
    check(MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &ready, &status),
          "lost contact with the master");
    if (ready) return status;
    if (spin > 100) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

// The master's own work is counted in CPU time of its thread: on a shared node, wall time
// would count the moments the scheduler gave its core to a worker.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double timeout_seconds() {
  const char* t = std::getenv("FLYER_MPI_TIMEOUT");
  return t != nullptr ? std::max(1.0, std::atof(t)) : 900.0;
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

void MpiSession::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

MpiEvaluator::MpiEvaluator(MpiSession& session) : session_(session) {
  if (session.size() < 2) {
    throw std::invalid_argument(
        "--evaluator mpi needs at least 2 ranks (a master and a worker): "
        "start it with mpirun -np N or srun");
  }
}

MpiEvaluator::~MpiEvaluator() {
  for (int w = 1; w < session_.size(); ++w) {
    MPI_Send(nullptr, 0, MPI_CHAR, w, kStop, MPI_COMM_WORLD);
  }
}

std::string MpiEvaluator::describe() const {
  return "mpi:" + std::to_string(session_.size()) + " ranks";
}

double MpiEvaluator::master_seconds_per_evaluation() const {
  return handed_out_ > 0 ? master_seconds_ / handed_out_ : 0.0;
}

void MpiEvaluator::greet() {
  slots_.assign(session_.size(), 0);
  sent_context_.assign(session_.size(), std::string());
  for (int k = 1; k < session_.size(); ++k) {
    MPI_Status status;
    const Json hello = Json::parse(receive(MPI_ANY_SOURCE, kHello, &status));
    slots_[status.MPI_SOURCE] = std::max(1, hello.value("threads", 1));
  }
  greeted_ = true;
}

std::vector<EvalResult> MpiEvaluator::evaluate(const EvalContext& context,
                                               const std::vector<EvalTask>& tasks,
                                               const EvalProgress& progress) {
  if (!greeted_) greet();
  std::vector<EvalResult> results(tasks.size());
  const double t_context = cpu_seconds();
  const std::string context_text = eval_context_to_json(context).dump();
  master_seconds_ += cpu_seconds() - t_context;
  const double timeout = timeout_seconds();
  std::size_t next = 0, done = 0;
  int busy = 0;
  auto hand_out = [&](int worker) {
    const double t0 = cpu_seconds();
    Json batch = Json::array();
    for (int s = 0; s < slots_[worker] && next < tasks.size(); ++s, ++next) {
      batch.push_back({{"index", next}, {"task", eval_task_to_json(tasks[next])}});
      ++handed_out_;
    }
    if (batch.empty()) return;
    // The context (species and options) travels only when the worker lacks it: it is most
    // of a message, and the same for a whole run.
    const bool fresh = sent_context_[worker] != context_text;
    send_within("{\"context\":" + (fresh ? context_text : std::string("null")) +
                    ",\"tasks\":" + batch.dump() + "}",
                worker, kWork, timeout);
    if (fresh) sent_context_[worker] = context_text;
    ++busy;
    master_seconds_ += cpu_seconds() - t0;
  };
  for (int w = 1; w < session_.size(); ++w) hand_out(w);
  while (busy > 0) {
    MPI_Status status;
    if (!wait_for(kResults, timeout, status)) {
      throw std::runtime_error("MPI: no result from any worker for " +
                               std::to_string(int(timeout)) + " s (a worker was lost?)");
    }
    const double t0 = cpu_seconds();
    const std::string text = receive(status.MPI_SOURCE, kResults);
    --busy;
    const Json reply = Json::parse(text);
    for (const Json& r : reply["results"]) {
      const std::size_t i = r["index"].get<std::size_t>();
      results[i] = eval_result_from_json(r["result"], "rank " + std::to_string(status.MPI_SOURCE));
      ++done;
    }
    master_seconds_ += cpu_seconds() - t0;
    if (progress) progress(static_cast<int>(done), static_cast<int>(tasks.size()));
    hand_out(status.MPI_SOURCE);
  }
  return results;
}

namespace {

// FLYER_MPI_FAULT="stop:RANK" or "fail:RANK" makes that worker stop itself (SIGSTOP) after
// greeting the master, or fail its first batch: the tests' way to a hung or failing worker
// at a known point.
std::string injected_fault(int rank) {
  const char* f = std::getenv("FLYER_MPI_FAULT");
  if (f == nullptr) return "";
  const std::string fault(f);
  const std::size_t colon = fault.find(':');
  if (colon == std::string::npos || fault.substr(colon + 1) != std::to_string(rank)) return "";
  return fault.substr(0, colon);
}

}  // namespace

int run_mpi_worker(MpiSession& session, int threads) {
  send(Json{{"threads", threads}, {"pid", static_cast<long long>(::getpid())}}.dump(), 0, kHello);
  const std::string fault = injected_fault(session.rank());
  if (fault == "stop") ::raise(SIGSTOP);
  ThreadPoolEvaluator pool(threads);
  bool have_context = false;
  EvalContext context;
  for (;;) {
    const MPI_Status status = wait_for_master();
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return 0;
    }
    const Json message = Json::parse(receive(0, kWork));
    if (!message["context"].is_null()) {
      context = eval_context_from_json(message["context"], "the master's context");
      have_context = true;
    }
    if (!have_context) throw std::runtime_error("MPI: the master sent work without its context");
    std::vector<EvalTask> tasks;
    std::vector<std::size_t> indices;
    for (const Json& t : message["tasks"]) {
      indices.push_back(t["index"].get<std::size_t>());
      tasks.push_back(eval_task_from_json(t["task"], context.species, "the master's task"));
    }
    if (fault == "fail") throw std::runtime_error("injected fault (FLYER_MPI_FAULT)");
    const std::vector<EvalResult> results = pool.evaluate(context, tasks);
    Json reply = {{"results", Json::array()}};
    for (std::size_t k = 0; k < results.size(); ++k) {
      reply["results"].push_back(
          {{"index", indices[k]}, {"result", eval_result_to_json(results[k])}});
    }
    send(reply.dump(), 0, kResults);
  }
}

}  // namespace flyer
