// The CSV module against Python's csv module (/usr/bin/python3, as CI has it), both ways, on
// random records of commas, quotes, CRs, LFs and spaces; then a robot named "r,1" through
// forage run, forage plot and pandas.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "forage/io/csv.hpp"
#include "test_support.hpp"

namespace forage {
namespace {

using Records = std::vector<std::vector<std::string>>;

const std::string kPython = "/usr/bin/python3";

Records random_records(std::uint32_t seed) {
  std::mt19937 rng(seed);
  const std::string alphabet = "ab ,\"\n\r;x";
  Records records;
  for (int r = 0; r < 200; ++r) {
    std::vector<std::string> fields(1 + rng() % 5);  // forage writes no record without a field
    for (std::string& f : fields) {
      const std::size_t n = rng() % 7;
      for (std::size_t k = 0; k < n; ++k) f += alphabet[rng() % alphabet.size()];
    }
    records.push_back(std::move(fields));
  }
  return records;
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(Csv, PythonReadsWhatWeWrite) {
  if (!std::filesystem::exists(kPython)) GTEST_SKIP() << "no " << kPython;
  const auto dir = test::temp_dir("csv-ours");
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const Records records = random_records(seed);
    std::string text;
    for (const auto& r : records) io::append_csv_record(text, r);
    write(dir / "ours.csv", text);
    const auto py = test::run_command(kPython + " -c 'import csv, json, sys; json.dump(list(csv.reader(open(sys.argv[1], "
                                      "newline=\"\"))), open(sys.argv[2], \"w\"))' " +
                                      (dir / "ours.csv").string() + " " + (dir / "read.json").string());
    ASSERT_EQ(py.status, 0) << py.out;
    EXPECT_EQ(nlohmann::json::parse(test::slurp(dir / "read.json")).get<Records>(), records) << "seed " << seed;
  }
}

TEST(Csv, WeReadWhatPythonWrites) {
  if (!std::filesystem::exists(kPython)) GTEST_SKIP() << "no " << kPython;
  const auto dir = test::temp_dir("csv-python");
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const Records records = random_records(100 + seed);
    write(dir / "records.json", nlohmann::json(records).dump());
    // Python's default, "\r\n" and minimal quoting; and "\n" with every field quoted: with
    // "\n" Python leaves a lone CR unquoted, and then "x\r\n" cannot be told from a CRLF
    // line, by Python's reader either (RFC 4180 quotes CRs).
    const std::string dialect = seed % 2 == 0 ? "lineterminator=\"\\r\\n\"" : "lineterminator=\"\\n\", quoting=csv.QUOTE_ALL";
    const auto py = test::run_command(kPython + " -c 'import csv, json, sys; csv.writer(open(sys.argv[2], \"w\", "
                                      "newline=\"\"), " + dialect +
                                      ").writerows(json.load(open(sys.argv[1])))' " +
                                      (dir / "records.json").string() + " " + (dir / "python.csv").string());
    ASSERT_EQ(py.status, 0) << py.out;
    const std::string text = test::slurp(dir / "python.csv");
    io::CsvReader reader(text);
    Records read;
    std::vector<std::string> fields;
    while (reader.next(fields)) {
      EXPECT_TRUE(reader.complete());
      read.push_back(fields);
    }
    EXPECT_EQ(read, records) << "seed " << seed;
  }
}

TEST(Csv, QuotesOnlyWhatMustBe) {
  std::string out;
  io::append_csv_record(out, {"r1", "r,1", "say \"hi\"", "two\nlines", ""});
  EXPECT_EQ(out, "r1,\"r,1\",\"say \"\"hi\"\"\",\"two\nlines\",\n");
  out.clear();
  io::append_csv_record(out, {""});
  EXPECT_EQ(out, "\"\"\n");
}

TEST(Csv, ReportsRecordLinesAndATornEnd) {
  const std::string text = "a,\"b\nc\"\nd,e\nf,\"g";
  io::CsvReader reader(text);
  std::vector<std::string> f;
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(f, (std::vector<std::string>{"a", "b\nc"}));
  EXPECT_EQ(reader.line(), 1u);
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(reader.line(), 3u);
  EXPECT_TRUE(reader.complete());
  ASSERT_TRUE(reader.next(f));
  EXPECT_EQ(f, (std::vector<std::string>{"f", "g"}));
  EXPECT_FALSE(reader.complete());
  EXPECT_FALSE(reader.next(f));
}

#ifdef FORAGE_BINARY
TEST(CsvCli, ARobotNamedWithACommaPlotsAndReadsInPandas) {
  const auto dir = test::temp_dir("csv-robot");
  write(dir / "comma.yaml",
        "name: comma\nbounds: [-20, -20, 20, 20]\ngoal: [10, 0]\n"
        "robots:\n  - {name: 'r,1', start: [-10, 0]}\n  - {name: 'say \"x\"', start: [-10, 5], goal: [10, 5]}\n");
  const std::string forage = FORAGE_BINARY;
  const auto run = test::run_command(forage + " run " + (dir / "comma.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(run.status, 0) << run.out;
  std::filesystem::remove(dir / "out" / "map.svg");
  const auto plot = test::run_command(forage + " plot " + (dir / "out").string());
  EXPECT_EQ(plot.status, 0) << plot.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "map.svg"));
  if (!std::filesystem::exists(kPython)) return;
  const auto py = test::run_command(kPython + " -c 'import pandas, sys; d = pandas.read_csv(sys.argv[1]); "
                                    "print(sorted(set(d.robot)), d.columns.size)' " +
                                    (dir / "out" / "trajectory.csv").string());
  EXPECT_EQ(py.status, 0) << py.out;
  EXPECT_EQ(py.out, "['r,1', 'say \"x\"'] 8\n");
}
#endif

}  // namespace
}  // namespace forage
