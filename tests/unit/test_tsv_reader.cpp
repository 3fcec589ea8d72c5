// The TSV reader reads back what TsvWriter writes (shortest round-trip
// numbers, nan) and names the file and line of a malformed row.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "granref/io/output.hpp"
#include "granref/io/tsv_reader.hpp"
#include "support/files.hpp"

using namespace granref;
namespace fs = std::filesystem;

TEST_CASE("TSV files read back exactly and malformed ones are refused", "[io]") {
  const fs::path dir = test::scratch_dir("tsv");
  fs::create_directories(dir);
  const std::string path = (dir / "a.tsv").string();
  {
    TsvWriter w(path, {"a comment"}, {"x", "y"});
    w.row({0.1, 1.0 / 3.0});
    w.row({-2e-300, NAN});
    w.commit();
  }
  const Table t = read_tsv(path);
  CHECK(t.columns == std::vector<std::string>{"x", "y"});
  CHECK(t.rows() == 2);
  CHECK(t.col("x")[0] == 0.1);
  CHECK(t.col("y")[0] == 1.0 / 3.0);
  CHECK(t.col("x")[1] == -2e-300);
  CHECK(std::isnan(t.col("y")[1]));
  CHECK_THROWS_WITH(t.col("z"), Catch::Contains("no column 'z'"));
  std::ofstream(dir / "bad.tsv") << "# x\ty\n1\t2\n3\tfoo\n";
  CHECK_THROWS_WITH(read_tsv((dir / "bad.tsv").string()), Catch::Contains("bad.tsv:3: not a number: 'foo'"));
  std::ofstream(dir / "short.tsv") << "# x\ty\n1\n";
  CHECK_THROWS_WITH(read_tsv((dir / "short.tsv").string()), Catch::Contains("too few columns"));
}
