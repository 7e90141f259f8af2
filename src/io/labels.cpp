// Beyond the paper: per-triangle label files: `.gt.txt` and `.pred.txt` (../shared/data/README.md).
#include <algorithm>

#include "readers.h"

namespace cadseg {

Labels readLabels(const std::string& path, int min_columns) {
  std::string data;
  {
    std::FILE* fp = std::fopen(path.c_str(), "rb");
    if (!fp) throw Error(path + ": cannot open label file");
    char buf[1 << 16];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, fp)) > 0) data.append(buf, n);
    std::fclose(fp);
  }
  Labels out;
  io::TextCursor cur(data);
  size_t lineno = 0;
  while (true) {
    const size_t before = cur.offset();
    if (before >= data.size()) break;
    std::string_view line = cur.restOfLine();
    ++lineno;
    io::TextCursor lc(line);
    std::string_view a = lc.next();
    if (a.empty()) {
      // Blank lines are only allowed at the end.
      if (cur.atEnd()) break;
      throw Error(path + ":" + std::to_string(lineno) + ": empty line; one line per triangle expected");
    }
    int64_t id;
    if (!io::parseInt(a, id)) throw Error(path + ":" + std::to_string(lineno) + ": bad id '" + std::string(a) + "'");
    std::string_view t = lc.next();
    if (t.empty() && min_columns >= 2)
      throw Error(path + ":" + std::to_string(lineno) + ": expected at least " + std::to_string(min_columns) +
                  " columns");
    std::string ty = t.empty() ? "unknown" : std::string(t);
    std::transform(ty.begin(), ty.end(), ty.begin(), [](unsigned char c) { return std::tolower(c); });
    out.ids.push_back(id);
    out.types.push_back(std::move(ty));
  }
  return out;
}

}  // namespace cadseg
