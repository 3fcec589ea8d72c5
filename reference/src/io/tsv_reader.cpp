#include "granref/io/tsv_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "granref/io/numbers.hpp"

namespace granref {

const std::vector<double>& Table::col(const std::string& name) const {
  const auto it = data.find(name);
  if (it == data.end()) throw std::runtime_error(source + ": no column '" + name + "'");
  return it->second;
}

Table read_tsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  Table t;
  t.source = path;
  std::string line, header;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line[0] == '#') {
      header = line.substr(line.find_first_not_of("# "));
      continue;
    }
    if (t.columns.empty()) {
      std::istringstream h(header);
      std::string name;
      while (std::getline(h, name, '\t')) t.columns.push_back(name);
      if (t.columns.empty()) throw std::runtime_error(path + ": no '# column' header before the data");
      for (const auto& c : t.columns) t.data[c];
    }
    std::istringstream row(line);
    std::string cell;
    std::size_t k = 0;
    while (std::getline(row, cell, '\t')) {
      if (k >= t.columns.size()) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": too many columns");
      const auto v = parse_number(cell);
      if (!v) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a number: '" + cell + "'");
      t.data[t.columns[k++]].push_back(*v);
    }
    if (k != t.columns.size()) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": too few columns");
  }
  return t;
}

}  // namespace granref
