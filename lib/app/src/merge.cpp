// SPDX-License-Identifier: MIT
// Merging the shards of one sweep or scan into the file the unsharded run writes.
#include <map>
#include <sstream>

#include "tapdyn/app/sweep.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

namespace {

/// Splits a command line produced by shell_join back into words.
std::vector<std::string> shell_split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool in_word = false, quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (quoted) {
      if (ch == '\'') quoted = false;
      else cur += ch;
    } else if (ch == '\'') {
      quoted = true;
      in_word = true;
    } else if (ch == '\\' && i + 1 < s.size()) {
      cur += s[++i];
      in_word = true;
    } else if (ch == ' ') {
      if (in_word) out.push_back(cur);
      cur.clear();
      in_word = false;
    } else {
      cur += ch;
      in_word = true;
    }
  }
  if (in_word) out.push_back(cur);
  return out;
}

/// The command without its --shard option and with its output replaced by `output`.
std::string unsharded_command(const std::string& cmd, const std::string& output) {
  const auto words = shell_split(cmd);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "--shard") { ++i; continue; }
    if (w.rfind("--shard=", 0) == 0) continue;
    if ((w == "-o" || w == "--output") && i + 1 < words.size()) {
      out.push_back(w);
      out.push_back(output);
      ++i;
      continue;
    }
    if (w.rfind("--output=", 0) == 0) { out.push_back("--output=" + output); continue; }
    if (w.rfind("-o", 0) == 0 && w.size() > 2 && w[2] != '-') { out.push_back("-o" + output); continue; }
    out.push_back(w);
  }
  return shell_join(out);
}

struct ShardFile {
  std::string path;
  TableText text;
  long long index = 0, count = 0;
};

}  // namespace

void merge_shards(const std::vector<std::string>& inputs, AtomicFile& out) {
  if (inputs.empty()) throw InvalidArgument("merge needs at least one shard file");
  std::vector<ShardFile> files;
  for (const auto& path : inputs) {
    ShardFile f{path, read_table_text(path), 0, 0};
    for (const auto& line : f.text.header) {
      if (line.rfind("shard = ", 0) == 0) {
        const std::string spec = line.substr(8, line.find(' ', 8) - 8);
        const Shard s = parse_shard(spec, "shard line of '" + path + "'");
        f.index = s.index;
        f.count = s.count;
      }
    }
    if (f.count == 0) throw InvalidArgument("'" + path + "' has no 'shard = K/N' line; it is not a shard of a sweep");
    files.push_back(std::move(f));
  }
  std::sort(files.begin(), files.end(), [](const ShardFile& a, const ShardFile& b) { return a.index < b.index; });
  const long long n = files.front().count;
  auto comparable = [](const TableText& t) {
    std::vector<std::string> lines;
    for (const auto& l : t.header)
      if (l.rfind("shard = ", 0) != 0 && l.rfind("command: ", 0) != 0) lines.push_back(l);
    return lines;
  };
  const auto ref = comparable(files.front().text);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const ShardFile& f = files[i];
    if (f.count != n) {
      throw InvalidArgument("'" + f.path + "' is shard " + std::to_string(f.index) + "/" + std::to_string(f.count) +
                            " but '" + files.front().path + "' is one of " + std::to_string(n));
    }
    if (i > 0 && f.index == files[i - 1].index) {
      throw InvalidArgument("shard " + std::to_string(f.index) + "/" + std::to_string(n) + " given twice ('" +
                            files[i - 1].path + "', '" + f.path + "')");
    }
    if (comparable(f.text) != ref || f.text.columns != files.front().text.columns) {
      throw InvalidArgument("'" + f.path + "' and '" + files.front().path +
                            "' come from different runs (their headers differ beyond the shard line)");
    }
  }
  if (static_cast<long long>(files.size()) != n) {
    std::string missing;
    long long expect = 1;
    for (const auto& f : files) {
      for (; expect < f.index; ++expect) missing += (missing.empty() ? "" : ", ") + std::to_string(expect);
      expect = f.index + 1;
    }
    for (; expect <= n; ++expect) missing += (missing.empty() ? "" : ", ") + std::to_string(expect);
    throw InvalidArgument("shards " + missing + " of " + std::to_string(n) + " are missing");
  }
  std::string header;
  for (const auto& l : files.front().text.header) {
    if (l.rfind("shard = ", 0) == 0) continue;
    if (l.rfind("command: ", 0) == 0) {
      header += "# command: " + unsharded_command(l.substr(9), out.path()) + "\n";
      continue;
    }
    header += "# " + l + "\n";
  }
  header += "#";
  for (const auto& c : files.front().text.columns) header += " " + c;
  header += "\n";
  out.write(header);
  for (const auto& f : files) out.write(f.text.body);
}

}  // namespace tapdyn::app
