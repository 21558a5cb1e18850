// The child process that runs assimp's readers (core/geometry/child_process.hpp): what the
// child returns arrives intact, its exceptions arrive as messages, and a crash, a hang or an
// allocation beyond its budget is an exception in the parent, never the parent's end.
#include <gtest/gtest.h>

#include <csignal>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/geometry/child_process.hpp"

namespace strand::geometry {
namespace {

std::string failure_of(const std::function<std::string()>& work, const ChildLimits& limits = {}) {
  try {
    run_in_child(work, limits);
  } catch (const ChildFailure& e) {
    return std::string("failure: ") + e.what();
  } catch (const std::runtime_error& e) {
    return std::string("error: ") + e.what();
  }
  return "no exception";
}

TEST(ChildProcess, ReturnsTheChildsBytesIntact) {
  std::string big(5'000'000, '\0');  // larger than a pipe's buffer, with every byte value
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>((i * 7919) % 256);
  EXPECT_EQ(run_in_child([&] { return big; }), big);
  EXPECT_EQ(run_in_child([] { return std::string(); }), "");
}

TEST(ChildProcess, WorkRunsInTheChildNotTheParent) {
  int touched = 0;
  run_in_child([&] {
    touched = 1;
    return std::string();
  });
  EXPECT_EQ(touched, 0);
}

TEST(ChildProcess, AnExceptionBecomesAnErrorWithItsMessage) {
  EXPECT_EQ(failure_of([]() -> std::string { throw std::invalid_argument("no line primitives"); }),
            "error: no line primitives");
}

TEST(ChildProcess, ACrashIsAFailureNamingTheSignal) {
  EXPECT_EQ(failure_of([]() -> std::string {
              std::raise(SIGSEGV);
              return "survived";
            }),
            "failure: stopped by signal SIGSEGV (Segmentation fault)");
  EXPECT_EQ(failure_of([]() -> std::string { std::abort(); }), "failure: stopped by signal SIGABRT (Aborted)");
}

TEST(ChildProcess, AnExitWithoutAnAnswerIsAFailure) {
  EXPECT_EQ(failure_of([]() -> std::string { std::_Exit(7); }), "failure: stopped with exit code 7 before it finished");
}

TEST(ChildProcess, AHangIsStoppedAtTheDeadline) {
  EXPECT_EQ(failure_of(
                []() -> std::string {
                  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
                },
                {0.3, std::size_t{1} << 30}),
            "failure: did not finish within 0.3 s and was stopped");
}

// Under AddressSanitizer a failed allocation ends the process (a failure, tested above)
// instead of throwing std::bad_alloc.
TEST(ChildProcess, AnAllocationBeyondTheBudgetFails) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer: a failed allocation aborts";
#endif
  const std::string e = failure_of(
      [] {
        std::vector<char> huge(std::size_t{4} << 30, 1);  // 4 GiB against a 256 MiB budget
        return std::string(1, huge.back());
      },
      {10.0, std::size_t{256} << 20});
  EXPECT_EQ(e, "error: std::bad_alloc");
}

}  // namespace
}  // namespace strand::geometry
