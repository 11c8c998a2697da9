// The CSV reader behind the plots: comment lines, units, clear errors.
#include <catch2/catch.hpp>
#include <string>

#include "core/CsvTable.h"
#include "core/Files.h"

using clogsim::CsvTable;
using clogsim::IoError;
using Catch::Matchers::Contains;

TEST_CASE("CsvTable reads clogsim's CSV layout: comments, a header, numbers", "[csv]") {
  const CsvTable t = CsvTable::parse("# program: x\n# time: t0\nstep,time, mean_vy\n0,0,1e-3\n# late comment\n10,1.5,-2\n",
                                     "mem");
  REQUIRE(t.rows() == 2);
  CHECK(t.columnNames() == std::vector<std::string>{"step", "time", "mean_vy"});
  CHECK(t.column("mean_vy") == std::vector<double>{1e-3, -2.0});
  CHECK(t.column("time")[1] == 1.5);
  CHECK(t.comments().size() == 3);
  CHECK(t.comments()[1] == "time: t0");
  CHECK(t.has("step"));
  CHECK_FALSE(t.has("flux"));
}

TEST_CASE("CsvTable errors name the file, the line and the column", "[csv]") {
  const CsvTable t = CsvTable::parse("a,b\n1,2\n", "run/timeseries.csv");
  CHECK_THROWS_WITH(t.column("k_over_k0"),
                    Contains("'run/timeseries.csv' has no column 'k_over_k0'") && Contains("columns: a, b"));
  CHECK_THROWS_AS(t.column("c"), IoError);
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,x\n", "f.csv"), Contains("line 2") && Contains("'x' in column 'b'"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1\n", "f.csv"), Contains("1 values for 2 columns"));
  CHECK_THROWS_WITH(CsvTable::parse("# only a comment\n", "f.csv"), Contains("no header"));
  CHECK_THROWS_WITH(CsvTable::read("/nonexistent/timeseries.csv"), Contains("no such file"));
}

TEST_CASE("CsvTable reads the test data files", "[csv]") {
  const CsvTable p = CsvTable::read(CLOGSIM_SOURCE_DIR "/tests/data/profile_small.csv");
  CHECK(p.rows() == 12);
  CHECK(p.column("x").front() == 0.5);
}
