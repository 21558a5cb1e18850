// strand sweep --mpi: the points shared among the processes of an MPI job (Boost.MPI).
//
// Rank 0 opens the output folder (and reads what --resume keeps), tells every rank which
// points are missing, and writes every row. The missing points are dealt round-robin: the
// k-th missing point goes to rank k mod size, and each rank computes its share on its own
// threads (--jobs, default 1). Every finished row goes to rank 0 as text, so the sorted
// sweep.csv is the one a threaded run writes, byte for byte. Rank 0 waits for messages by
// polling (MPI_Iprobe and a short sleep), so that waiting does not take a core from the
// computing threads.
#include <boost/mpi.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <chrono>
#include <iostream>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "apps/strand/command.hpp"
#include "apps/strand/sweep_command.hpp"
#include "apps/strand/sweep_output.hpp"
#include "core/api/error.hpp"
#include "core/run/interrupt.hpp"

namespace strand::cli {

namespace {

namespace mpi = boost::mpi;

enum Tag : int { kRow = 1, kDone = 2 };

/// What rank 0 tells everyone before the work starts.
struct Plan {
  std::string error;         ///< non-empty: rank 0 could not open the output; all stop
  std::vector<int> missing;  ///< the points to compute, ascending

  template <class Archive>
  void serialize(Archive& archive, unsigned) {
    archive & error & missing;
  }
};

/// A finished point on its way to rank 0.
struct RowMessage {
  int index = 0;
  bool failed = false;
  std::string row;

  template <class Archive>
  void serialize(Archive& archive, unsigned) {
    archive & index & failed & row;
  }
};

std::vector<int> share_of(const std::vector<int>& missing, int rank, int size) {
  std::vector<int> mine;
  for (std::size_t k = static_cast<std::size_t>(rank); k < missing.size(); k += static_cast<std::size_t>(size))
    mine.push_back(missing[k]);
  return mine;
}

/// Rank 0: opens the folder, broadcasts the plan, computes its share on a thread while the
/// main thread receives the other ranks' rows; writes all of them.
int rank_zero(const SweepCommandOptions& options, const SweepEvaluator& evaluator, mpi::communicator& world,
              int jobs) {
  const auto started = std::chrono::steady_clock::now();
  Plan plan;
  std::unique_ptr<SweepOutput> output;
  try {
    output = std::make_unique<SweepOutput>(options.out_dir, evaluator.definition(), options.resume, options.force);
    plan.missing = output->missing();
  } catch (const std::exception& e) {  // told to every rank, so that none waits for ever
    plan.error = e.what();
  }
  mpi::broadcast(world, plan, 0);
  if (!plan.error.empty()) throw Error(plan.error);

  std::mutex output_mutex;
  SweepProgress progress(output->total(), output->done(), !options.quiet && isatty(STDERR_FILENO));
  auto add = [&](int index, const std::string& row, bool failed) {
    std::lock_guard lock(output_mutex);
    output->add(index, row, failed);
    progress.update(output->done(), output->failed());
  };
  bool local_finished = true;
  std::exception_ptr local_error;
  std::thread local([&] {
    try {
      local_finished = evaluate_points(evaluator, share_of(plan.missing, 0, world.size()), jobs,
                                       [&](const SweepPointResult& r) { add(r.index, sweep_csv_row(r), r.failed); });
    } catch (...) {
      local_error = std::current_exception();
    }
  });
  int ranks_running = world.size() - 1;
  bool all_finished = true;
  while (ranks_running > 0) {
    const auto status = world.iprobe(mpi::any_source, mpi::any_tag);
    if (!status) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    if (status->tag() == kRow) {
      RowMessage m;
      world.recv(status->source(), kRow, m);
      add(m.index, m.row, m.failed);
    } else {
      bool finished = false;
      world.recv(status->source(), kDone, finished);
      all_finished = all_finished && finished;
      --ranks_running;
    }
  }
  local.join();
  progress.finish();
  if (local_error) std::rethrow_exception(local_error);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const bool complete = output->finish(!(all_finished && local_finished), wall, jobs, world.size());
  return report_sweep(options, *output, complete, wall);
}

/// Other ranks: compute the share, send each row to rank 0 as it finishes, then say done.
int other_rank(const SweepEvaluator& evaluator, mpi::communicator& world, int jobs) {
  Plan plan;
  mpi::broadcast(world, plan, 0);
  if (!plan.error.empty()) return kBadInput;  // rank 0 prints it
  // evaluate_points calls this one point at a time: MPI_THREAD_SERIALIZED is enough.
  const bool finished = evaluate_points(evaluator, share_of(plan.missing, world.rank(), world.size()), jobs,
                                        [&](const SweepPointResult& r) {
                                          world.send(0, kRow, RowMessage{r.index, r.failed, sweep_csv_row(r)});
                                        });
  world.send(0, kDone, finished);
  return finished ? kOk : kInterrupted;
}

}  // namespace

bool built_with_mpi() { return true; }

int mpi_sweep(const SweepCommandOptions& options, const SweepDefinition& definition, Registry& registry) {
  mpi::environment environment(mpi::threading::serialized, false);  // errors end every rank cleanly
  if (environment.thread_level() < mpi::threading::serialized)
    throw Error("strand sweep --mpi: the MPI library does not support MPI_THREAD_SERIALIZED");
  mpi::communicator world;
  const int jobs = options.jobs > 0 ? options.jobs : 1;
  const SweepEvaluator evaluator(definition, registry);
  evaluator.check_definition();  // the same input on every rank: the same error everywhere
  install_interrupt_handlers();
  return world.rank() == 0 ? rank_zero(options, evaluator, world, jobs) : other_rank(evaluator, world, jobs);
}

}  // namespace strand::cli
