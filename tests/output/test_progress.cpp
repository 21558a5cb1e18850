// Progress of strand run: the reporter (throttling, JSON fields, the terminal line) with a
// fake clock, and `strand run --log json` / `--quiet` end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/run/progress.hpp"
#include "output_test_support.hpp"

namespace strand {
namespace {

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() == '{') out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(Progress, JsonEventsAreThrottledToTenASecond) {
  double now = 100.0;
  std::ostringstream out;
  ProgressReporter p(ProgressReporter::Style::json_lines, out, 10.0, [&] { return now; });
  RunReport r;
  for (int step = 0; step <= 100; ++step) {  // a step every 1/32 s: an update every 4th
    now = 100.0 + step / 32.0;
    r.steps = step;
    r.newton_iterations = 2 * step;
    p.on_step(r, 0.1 * step);
  }
  r.completed = true;
  r.t_reached = 10.0;
  p.finish(r);
  const auto events = json_lines(out.str());
  ASSERT_EQ(events.size(), 26u + 1u);  // steps 0, 4, ..., 100, then the end
  EXPECT_EQ(events[0]["event"], "progress");
  EXPECT_TRUE(events[0]["steps_per_s"].is_null());  // nothing to measure a rate on yet
  EXPECT_TRUE(events[0]["remaining_s"].is_null());
  const auto& second = events[1];  // 4 steps in 1/8 s, at t = 0.4 of 10
  EXPECT_EQ(second["steps"], 4);
  EXPECT_EQ(second["newton_iterations"], 8);
  EXPECT_NEAR(second["t"].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(second["fraction"].get<double>(), 0.04, 1e-12);
  EXPECT_NEAR(second["steps_per_s"].get<double>(), 32.0, 1e-9);
  EXPECT_NEAR(second["remaining_s"].get<double>(), 3.0, 1e-9);  // 9.6 more units of t at 3.2 per second
  for (std::size_t k = 1; k + 1 < events.size(); ++k)
    EXPECT_GE(events[k]["elapsed_s"].get<double>() - events[k - 1]["elapsed_s"].get<double>(), 0.1);
  EXPECT_EQ(events.back()["event"], "end");
  EXPECT_EQ(events.back()["status"], "completed");
  EXPECT_EQ(events.back()["steps"], 100);
}

TEST(Progress, TerminalLineIsRedrawnInPlaceAndClearedAtTheEnd) {
  double now = 0.0;
  std::ostringstream out;
  ProgressReporter p(ProgressReporter::Style::terminal_line, out, 30.0, [&] { return now; });
  RunReport r;
  p.on_step(r, 0.0);
  now = 2.0;
  r.steps = 100;
  r.newton_iterations = 250;
  p.on_step(r, 15.0);
  const std::string text = out.str();
  EXPECT_EQ(text.rfind("\r\033[K", 0), 0u);
  EXPECT_NE(text.find("\r\033[Kt = 15 / 30 (50%)  100 steps  250 Newton iterations  50 steps/s  0:02 left"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line, redrawn
  p.finish(r);
  EXPECT_EQ(out.str().substr(out.str().size() - 4), "\r\033[K");
}

struct Result {
  int code;
  std::string out, err;
};

// Runs the strand command with stdout and stderr to separate files (neither a terminal).
Result strand_run(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(STRAND_EXECUTABLE) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(out.string()), test::read_file(err.string())};
}

const std::string kDemo = STRAND_SOURCE_DIR "/apps/scenarios/demo/spring_chain.yaml";

TEST(ProgressCli, LogJsonPrintsOneObjectPerEventOnStderr) {
  const auto dir = test::fresh_dir("log_json");
  const Result r = strand_run("run " + kDemo + " --out " + (dir / "run").string() + " --log json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto events = json_lines(r.err);
  ASSERT_GE(events.size(), 2u) << r.err;
  std::size_t lines = 0;
  for (char c : r.err) lines += c == '\n';
  EXPECT_EQ(lines, events.size()) << "stderr holds only the JSON lines:\n" << r.err;
  EXPECT_EQ(events.front()["event"], "progress");
  EXPECT_EQ(events.front()["steps"], 0);
  EXPECT_EQ(events.back()["event"], "end");
  EXPECT_EQ(events.back()["status"], "completed");
  EXPECT_EQ(events.back()["steps"], 1000);
  EXPECT_EQ(events.back()["t"], 5.0);
  EXPECT_NE(r.out.find("completed t = 5"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(ProgressCli, NoProgressWhenStderrIsNotATerminalAndQuietSilencesTheSummary) {
  const auto dir = test::fresh_dir("quiet");
  const Result plain = strand_run("run " + kDemo + " --out " + (dir / "a").string(), dir);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(plain.err, "");
  const Result quiet = strand_run("run " + kDemo + " --out " + (dir / "b").string() + " --quiet", dir);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
  std::filesystem::remove_all(dir);
}

TEST(ProgressCli, OnATerminalTheLineIsDrawn) {
  // script(1) gives the command a pseudo-terminal; skip where it is missing.
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  const auto dir = test::fresh_dir("tty");
  const std::string log = (dir / "typescript").string();
  const std::string cmd = "script -qefc '" + std::string(STRAND_EXECUTABLE) + " run " + kDemo + " --out " +
                          (dir / "run").string() + "' " + log + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string typescript = test::read_file(log);
  EXPECT_NE(typescript.find("\r\033[Kt = "), std::string::npos) << typescript;
  EXPECT_NE(typescript.find("Newton iterations"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace strand
