// Fuzz target: the JSON summaries granref analyze reads (a campaign's
// manifest.json, and each replica's <id>.json): the input is written as the
// manifest of a scratch campaign folder whose every replica's summary is the
// same input and whose bins are one valid table, then analysed.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "contract.hpp"
#include "granref/analysis/campaign_analysis.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const fs::path dir = fs::temp_directory_path() / ("granref-fuzz-summaries-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "replicas");
  const std::string text = granref::fuzz::text(data, size);
  std::ofstream(dir / "manifest.json") << text;
  for (const char* id : {"s0001-d10-q1", "s0002-d10-q1"}) {
    std::ofstream(dir / "replicas" / (std::string(id) + ".json")) << text;
    std::ofstream(dir / "replicas" / (std::string(id) + ".bins.tsv"))
        << "# tau_lo\ttau_hi\ttau_mean\tn\tK\tdK\tK_dK\n1\t1.2\t1.1\t4\t0.5\tnan\tnan\n";
  }
  return granref::fuzz::hold([&] { granref::analysis::analyze_campaign(dir.string(), {}); });
}
