// illum::logMessage: the application's handler receives the library's messages; an empty
// handler restores the default (stderr, one line).

#include "illum/log.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace illum;

TEST(Log, TheHandlerReceivesEachMessageAndAnEmptyOneRestoresStderr) {
  std::vector<std::pair<LogLevel, std::string>> got;
  setLogHandler([&got](LogLevel level, const std::string& m) { got.emplace_back(level, m); });
  logMessage(LogLevel::Warning, "font missing");
  logMessage(LogLevel::Error, "embree error 3: out of memory");
  setLogHandler({});
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, LogLevel::Warning);
  EXPECT_EQ(got[0].second, "font missing");
  EXPECT_EQ(got[1].first, LogLevel::Error);
  testing::internal::CaptureStderr();
  logMessage(LogLevel::Warning, "font missing");
  logMessage(LogLevel::Error, "embree error 3: out of memory");
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "illum: warning: font missing\nillum: embree error 3: out of memory\n");
  EXPECT_EQ(got.size(), 2u);
}
