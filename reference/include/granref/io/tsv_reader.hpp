#pragma once
// Reads the TSV files granref writes: '#' comment lines, the last of which
// names the columns ("# a<TAB>b..."), then rows of numbers ("nan" allowed).
// A missing column, a short row or a non-number is an error naming the file
// and the line.
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace granref {

struct Table {
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> data;
  const std::vector<double>& col(const std::string& name) const;  // throws if absent
  std::size_t rows() const { return data.empty() ? 0 : data.begin()->second.size(); }
  std::string source;
};

// Throws DataFileError (core/errors.hpp) naming the file and the line.
Table read_tsv(const std::string& path);
Table parse_tsv(std::istream& in, const std::string& source);

}  // namespace granref
