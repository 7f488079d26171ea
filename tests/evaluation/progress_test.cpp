// The progress display: plain lines for logs, an in-place bar with ETA on a terminal.
#include "evaluation/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace sc::evaluation {
namespace {

// Runs `body` on a Progress writing into memory and returns what it wrote.
template <typename Body>
std::string captured(bool terminal, size_t total, Body body) {
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&buffer, &size);
  {
    Progress progress(out, terminal, total);
    body(progress);
  }
  std::fclose(out);
  std::string text(buffer, size);
  std::free(buffer);
  return text;
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::string text = captured(false, 3, [](Progress& p) {
    p.resumed(1);
    p.start("P2");
    p.pipeline("shop");
    p.finish("P2", "2 plans");
    p.close();
  });
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find('\033'), std::string::npos) << text;
  EXPECT_EQ(text.rfind("resuming: 1 of 3 problems already finished\n[2/3] P2: 2 plans (", 0), 0u) << text;
  EXPECT_NE(text.find(" s, ETA 0:00)\n"), std::string::npos) << text;  // one left, planned in no time
}

TEST(Progress, ATerminalGetsOneRedrawnLineWithBarProblemAndEta) {
  std::string text = captured(true, 4, [](Progress& p) {
    p.start("P1");
    p.pipeline("chimp");
    p.finish("P1", "ok");
    p.close();
  });
  EXPECT_NE(text.find("\r\033[K[------------------------------] 0/4 P1 (chimp)  ETA ?"), std::string::npos) << text;
  EXPECT_NE(text.find("\r\033[K[#######-----------------------] 1/4  ETA 0:00"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, ClockAndBar) {
  EXPECT_EQ(Progress::clock_text(0), "0:00");
  EXPECT_EQ(Progress::clock_text(65), "1:05");
  EXPECT_EQ(Progress::clock_text(3723), "1:02:03");
  EXPECT_EQ(Progress::bar_text(1, 4, 8), "[##------]");
  EXPECT_EQ(Progress::bar_text(4, 4, 4), "[####]");
  EXPECT_EQ(Progress::bar_text(0, 0, 2), "[##]");
}

}  // namespace
}  // namespace sc::evaluation
