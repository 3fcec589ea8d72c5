// Fuzz target: a granref TSV table (the bins, slips and series granref
// analyze and the campaign read back), its columns then looked up by name.
#include <sstream>

#include "contract.hpp"
#include "granref/io/tsv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  return granref::fuzz::hold([&] {
    std::istringstream in(granref::fuzz::text(data, size));
    const granref::Table t = granref::parse_tsv(in, "fuzz.tsv");
    for (const auto& c : t.columns) (void)t.col(c).size();
    (void)t.rows();
  });
}
