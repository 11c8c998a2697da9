// The .pvd index at a restart (io/PvdIndex.h): rebuilt from the files on
// disk, where a run continued on another number of MPI ranks mixes plain
// files (.vti) and parallel ones (.pvti, with a piece per rank).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "io/PvdIndex.h"

using namespace clogsim;
namespace fs = std::filesystem;

TEST_CASE("A rebuilt index lists plain and parallel files, not pieces, and drops the future", "[io][mpi]") {
  const fs::path dir = test::tempDir("pvd_index_mixed");
  fs::create_directories(dir / "fields");
  auto touch = [&](const std::string& name) { std::ofstream(dir / "fields" / name) << "x"; };
  touch("fields_000000000100.vti");   // one process
  touch("fields_000000000200.pvti");  // then 2 ranks
  touch("fields_000000000200_p0.vti");
  touch("fields_000000000200_p1.vti");
  touch("fields_000000000300.pvti");  // after the checkpoint at 250: abandoned
  touch("fields_000000000300_p0.vti");
  touch("fields_000000000300_p1.vti");
  touch("fields_000000000300_p1.vti.tmp.12");  // not a series file: left alone
  PvdIndex index((dir / "fields.pvd").string());
  CHECK(index.rebuildUpTo(250, 0.1, "fields", "vti") == 2);  // no index was there
  REQUIRE(index.entries().size() == 2);
  CHECK(index.entries()[0].file == "fields/fields_000000000100.vti");
  CHECK(index.entries()[1].file == "fields/fields_000000000200.pvti");
  CHECK(index.entries()[1].time == Approx(20.0));
  CHECK(fs::exists(dir / "fields" / "fields_000000000200_p1.vti"));  // listed through its .pvti
  CHECK(!fs::exists(dir / "fields" / "fields_000000000300.pvti"));
  CHECK(!fs::exists(dir / "fields" / "fields_000000000300_p0.vti"));
  CHECK(!fs::exists(dir / "fields" / "fields_000000000300_p1.vti"));
  CHECK(fs::exists(dir / "fields" / "fields_000000000300_p1.vti.tmp.12"));
  PvdIndex again((dir / "fields.pvd").string());
  CHECK(again.rebuildUpTo(250, 0.1, "fields", "vti") == 0);  // the rewritten index is right
}
