#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coder/core/csv_log.h"
#include "coder/core/error.h"
#include "coder/core/metrics.h"

namespace coder {
namespace core {
namespace {

std::string tempPath(const char* name) {
  return "/tmp/coder_test_csv_" + std::to_string(::getpid()) + "_" + name + ".csv";
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(CsvLog, WritesTheHeaderOnceAndCountsRowsAcrossReopening) {
  const std::string path = tempPath("count");
  std::remove(path.c_str());
  {
    CsvLog log(path, "a,b");
    EXPECT_EQ(log.rows(), 0U);
    log.row() << "1,2\n";
    log.row() << "3,4\n";
    log.flush();
    EXPECT_EQ(log.rows(), 2U);
  }
  {
    CsvLog log(path, "a,b");
    EXPECT_EQ(log.rows(), 2U);
    log.row() << "5,6\n";
  }
  EXPECT_EQ(contents(path), "a,b\n1,2\n3,4\n5,6\n");
  std::remove(path.c_str());
}

TEST(CsvLog, EndsARowAKillCutShortBeforeAppending) {
  const std::string path = tempPath("torn");
  put(path, "a,b\n1,2\n3,");
  {
    CsvLog log(path, "a,b");
    EXPECT_EQ(log.rows(), 2U);
    log.row() << "5,6\n";
  }
  EXPECT_EQ(contents(path), "a,b\n1,2\n3,\n5,6\n");
  std::remove(path.c_str());
}

TEST(CsvLog, AFileWithoutTheNewLastColumnsGetsNanInThem) {
  const std::string path = tempPath("added");
  put(path, "a,b\n1,2\n3,4\n");
  {
    CsvLog log(path, "a,b,c,d");
    EXPECT_EQ(log.rows(), 2U);
    log.row() << "5,6,7,8\n";
  }
  EXPECT_EQ(contents(path), "a,b,c,d\n1,2,nan,nan\n3,4,nan,nan\n5,6,7,8\n");
  std::remove(path.c_str());
}

TEST(CsvLog, RefusesAFileWithOtherColumnsAndLeavesItAlone) {
  const std::string path = tempPath("other");
  for (const char* header : {"a,b", "a,c,d", "ab"}) {
    put(path, "a,x\n1,2\n");
    try {
      CsvLog log(path, header);
      ADD_FAILURE() << "no error for header " << header;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": its columns 'a,x' are not"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(contents(path), "a,x\n1,2\n");
  }
  std::remove(path.c_str());
}

TEST(CsvLog, KeepRowsCutsBackToTheCheckpointsRows) {
  const std::string path = tempPath("keep");
  put(path, "a,b\n1,2\n3,4\n5,6\n7,");
  EXPECT_EQ(CsvLog::keepRows(path, 1), 3U);  // two complete rows and a torn one
  EXPECT_EQ(contents(path), "a,b\n1,2\n");
  EXPECT_EQ(CsvLog::keepRows(path, 1), 0U);
  EXPECT_EQ(CsvLog::keepRows(path, 5), 0U);  // fewer rows than asked: untouched
  EXPECT_EQ(contents(path), "a,b\n1,2\n");
  EXPECT_EQ(CsvLog::keepRows(path, 0), 1U);
  EXPECT_EQ(contents(path), "a,b\n");
  CsvLog log(path, "a,b");
  EXPECT_EQ(log.rows(), 0U);
  std::remove(path.c_str());
  EXPECT_EQ(CsvLog::keepRows(path, 0), 0U);  // missing: nothing to do
  EXPECT_FALSE(std::ifstream(path).good());
}

TEST(CsvLog, KeepRowsUpToCutsAtTheFirstRowPastTheCount) {
  const std::string path = tempPath("upto");
  put(path, "updates,loss\n50,1\n100,2\n150,3\n200,4\n");
  EXPECT_EQ(CsvLog::keepRowsUpTo(path, 120), 2U);
  EXPECT_EQ(contents(path), "updates,loss\n50,1\n100,2\n");
  EXPECT_EQ(CsvLog::keepRowsUpTo(path, 100), 0U);
  put(path, "updates,loss\n50,1\nnot a number,2\n100,3\n100");
  EXPECT_EQ(CsvLog::keepRowsUpTo(path, 1000), 3U);  // stops at the first it cannot read
  EXPECT_EQ(contents(path), "updates,loss\n50,1\n");
  put(path, "updates,loss\n50,1\n60");  // a torn last row goes even below the limit
  EXPECT_EQ(CsvLog::keepRowsUpTo(path, 1000), 1U);
  EXPECT_EQ(contents(path), "updates,loss\n50,1\n");
  std::remove(path.c_str());
  EXPECT_EQ(CsvLog::keepRowsUpTo(path, 0), 0U);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) {
    out.push_back(f);
  }
  return out;
}

TEST(Metric, IsTheValueOfItsKeyOrNanWhenTheMetricsLackIt) {
  const Metrics m{{"critic_loss", 0.5}, {"alpha", 0}};
  EXPECT_EQ(metric(m, "critic_loss"), 0.5);
  EXPECT_EQ(metric(m, "alpha"), 0.0);
  EXPECT_TRUE(std::isnan(metric(m, "actor_loss")));
  EXPECT_TRUE(std::isnan(metric(Metrics{}, "critic_loss")));
}

// train.csv rows, as the learner node and coder_experiment both write them:
// one field per column, each metric under its own name, nan for a missing one.
TEST(TrainLogRow, PutsEachMetricUnderItsColumnAndNanForAMissingOne) {
  const Metrics m{{"critic_loss", 0.5},   {"actor_loss", -3.25},   {"alpha", 0.08},
                  {"entropy", 4.5},       {"mean_q", 12},          {"policy_entropy", -1.5},
                  {"max_target", 101.25}, {"actor_bc_share", 0.25}};
  const std::string row = trainLogRow(400, m, 61.5);
  ASSERT_FALSE(row.empty());
  EXPECT_EQ(row.back(), '\n');
  const std::vector<std::string> names = fields(kTrainLogColumns);
  const std::vector<std::string> values = fields(row.substr(0, row.size() - 1));
  ASSERT_EQ(values.size(), names.size()) << row;
  const std::map<std::string, std::string> expected{
      {"updates", "400"},       {"critic_loss", "0.5"},    {"actor_loss", "-3.25"},
      {"alpha", "0.08"},        {"entropy", "4.5"},        {"mean_q", "12"},
      {"bc_loss", "nan"},       {"elapsed", "61.5"},       {"policy_entropy", "-1.5"},
      {"max_target", "101.25"}, {"actor_bc_share", "0.25"}};
  for (std::size_t i = 0; i < names.size(); ++i) {
    ASSERT_TRUE(expected.count(names[i])) << "a column this test does not know: " << names[i];
    EXPECT_EQ(values[i], expected.at(names[i])) << "column " << names[i];
  }
}

}  // namespace
}  // namespace core
}  // namespace coder
