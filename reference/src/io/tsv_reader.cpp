#include "granref/io/tsv_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "granref/core/errors.hpp"
#include "granref/io/numbers.hpp"

namespace granref {

const std::vector<double>& Table::col(const std::string& name) const {
  const auto it = data.find(name);
  if (it == data.end()) throw DataFileError(source + ": no column '" + name + "'");
  return it->second;
}

Table read_tsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path + ": cannot open");
  return parse_tsv(in, path);
}

Table parse_tsv(std::istream& in, const std::string& path) {
  Table t;
  t.source = path;
  std::string line, header;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::size_t from = line.find_first_not_of("# ");
      header = from == std::string::npos ? std::string() : line.substr(from);
      continue;
    }
    if (t.columns.empty()) {
      std::istringstream h(header);
      std::string name;
      while (std::getline(h, name, '\t')) t.columns.push_back(name);
      if (t.columns.empty()) throw DataFileError(path + ": no '# column' header before the data");
      for (const auto& c : t.columns)
        if (!t.data.emplace(c, std::vector<double>{}).second)
          throw DataFileError(path + ":" + std::to_string(line_no) + ": column '" + c + "' named twice in the header");
    }
    std::istringstream row(line);
    std::string cell;
    std::size_t k = 0;
    while (std::getline(row, cell, '\t')) {
      if (k >= t.columns.size()) throw DataFileError(path + ":" + std::to_string(line_no) + ": too many columns");
      const auto v = parse_number(cell);
      if (!v) throw DataFileError(path + ":" + std::to_string(line_no) + ": not a number: '" + cell + "'");
      t.data[t.columns[k++]].push_back(*v);
    }
    if (k != t.columns.size()) throw DataFileError(path + ":" + std::to_string(line_no) + ": too few columns");
  }
  return t;
}

}  // namespace granref
