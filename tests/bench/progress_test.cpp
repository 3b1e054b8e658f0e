#include "bench/cli/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

using mb::bench::Progress;

namespace {

std::string readAll(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(Progress, Format) {
  EXPECT_EQ(Progress::format("demos", 5, 10, 2.0, 10), "demos [#####.....] 5/10 2.50/s ETA 0:02");
  EXPECT_EQ(Progress::format("demos", 0, 10, 0.0, 10), "demos [..........] 0/10 -/s");
  EXPECT_EQ(Progress::format("x", 10, 10, 4.0, 4), "x [####] 10/10 2.50/s in 0:04");
  EXPECT_EQ(mb::bench::formatDuration(3725), "1:02:05");
  EXPECT_EQ(mb::bench::formatDuration(65), "1:05");
}

// Inside the main job every bar says the job's stage and how long the job has run.
TEST(Progress, BarsInsideTheMainJobNameItsStage) {
  mb::bench::JobContext job{"run-default stage 7 of 10: benchmark sweep", 1000.0};
  EXPECT_EQ(mb::bench::formatJobPrefix(job, 1754.0), "[run-default stage 7 of 10: benchmark sweep, 12:34 into the job] ");
  job.start_epoch_s = -1;
  EXPECT_EQ(mb::bench::formatJobPrefix(job, 1754.0), "[run-default stage 7 of 10: benchmark sweep] ");
  EXPECT_EQ(mb::bench::formatJobPrefix(mb::bench::JobContext{}, 1754.0), "");

  ::setenv("MB_JOB_STAGE", "stage 2 of 3: demos", 1);
  ::setenv("MB_JOB_START", "not a time", 1);
  std::FILE* f = std::tmpfile();
  {
    Progress p("job", 2, Progress::Mode::Lines, f);
    p.advance(2);
  }
  ::unsetenv("MB_JOB_STAGE");
  ::unsetenv("MB_JOB_START");
  const mb::bench::JobContext unset = mb::bench::jobContextFromEnvironment();
  EXPECT_TRUE(unset.stage.empty());
  EXPECT_LT(unset.start_epoch_s, 0);
  const std::string out = readAll(f);
  std::fclose(f);
  EXPECT_EQ(out.rfind("[stage 2 of 3: demos] job [", 0), 0u) << out;
}

TEST(Progress, PlainLinesAboutEveryFivePercent) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("work", 200, Progress::Mode::Lines, f);
    for (int i = 0; i < 200; ++i) p.advance();
  }
  std::string out = readAll(f);
  std::fclose(f);
  EXPECT_EQ(out.find('\r'), std::string::npos);
  const int lines = countLines(out);
  EXPECT_GE(lines, 15);
  EXPECT_LE(lines, 22);
  EXPECT_NE(out.find("work [########################] 200/200"), std::string::npos) << out;
}

TEST(Progress, FewItemsPrintEachAndFinal) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("few", 3, Progress::Mode::Lines, f);
    for (int i = 0; i < 3; ++i) p.advance();
  }
  std::string out = readAll(f);
  std::fclose(f);
  EXPECT_EQ(countLines(out), 3) << out;  // 1/3, 2/3 and the final 3/3
}

TEST(Progress, TtyRedrawsInPlace) {
  std::FILE* f = std::tmpfile();
  {
    Progress p("tty", 4, Progress::Mode::Tty, f);
    for (int i = 0; i < 4; ++i) p.advance();
  }
  std::string out = readAll(f);
  std::fclose(f);
  EXPECT_NE(out.find('\r'), std::string::npos);
  EXPECT_EQ(countLines(out), 1) << out;
  EXPECT_NE(out.find("4/4"), std::string::npos);
}

TEST(Progress, ThreadSafeCount) {
  std::FILE* f = std::tmpfile();
  Progress p("mt", 4000, Progress::Mode::Lines, f);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) p.advance();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(p.done(), 4000);
  p.finish();
  std::fclose(f);
}
