// SPDX-License-Identifier: MIT
// Merging the shards of one sweep or scan into the file the unsharded run writes.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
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

/// Checks a shard's body against its last line (shard_check_line: row count and FNV-1a hash)
/// and every row against the header's columns (field count, finite numbers), and strips that
/// line. Throws InvalidArgument naming the file and what is wrong.
void verify_body(ShardFile& f) {
  std::string& body = f.text.body;
  const auto fail = [&](const std::string& what) { throw InvalidArgument("shard '" + f.path + "' is damaged: " + what); };
  {
    // The file itself, not the parsed text (which ends every line with a newline).
    std::ifstream raw(f.path, std::ios::binary | std::ios::ate);
    const auto size = static_cast<std::streamoff>(raw.tellg());
    char last = '\n';
    if (size > 0) {
      raw.seekg(size - 1);
      raw.get(last);
    }
    if (last != '\n') fail("its last line is cut (no newline at the end of the file)");
  }
  const std::size_t end = body.size();
  if (end == 0) fail("it does not end with its '# shard check' line (it has a header only: truncated)");
  const std::size_t before = end >= 2 ? body.rfind('\n', end - 2) : std::string::npos;
  const std::size_t start = before == std::string::npos ? 0 : before + 1;
  long long rows = 0;
  std::uint64_t hash = 0;
  if (!parse_shard_check_line(std::string_view(body).substr(start), rows, hash))
    fail("it does not end with its '# shard check' line (truncated, or not written by this version of tapdyn)");
  body.resize(start);
  if (fnv1a(body) != hash) fail("its rows do not match the checksum of its '# shard check' line (edited or corrupted)");
  long long found = 0;
  std::size_t pos = 0, line_no = 0;
  while (pos < body.size()) {
    const std::size_t nl = body.find('\n', pos);
    const std::string_view line(body.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    ++found;
    std::size_t fields = 0, i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + j, v);
      if (ec != std::errc() || ptr != line.data() + j || !std::isfinite(v))
        fail("data line " + std::to_string(line_no) + " has '" + std::string(line.substr(i, j - i)) +
             "', not a finite number");
      ++fields;
      i = j;
    }
    if (fields != f.text.columns.size())
      fail("data line " + std::to_string(line_no) + " has " + std::to_string(fields) + " fields; the header names " +
           std::to_string(f.text.columns.size()) + " columns");
  }
  if (found != rows)
    fail("it holds " + std::to_string(found) + " rows but its '# shard check' line records " + std::to_string(rows));
}

/// Lines that differ between the shards of one run by design: a flow sweep's outcome tally
/// ("orbits = …", "first_failure = …"), summed or taken from the first shard that has one.
bool is_tally_line(const std::string& l) { return l.rfind("orbits = ", 0) == 0 || l.rfind("first_failure = ", 0) == 0; }

/// Sum of the flow-sweep tallies "orbits = T: a ok, b short of crossings (time limit), c failed".
std::string summed_tally(const std::vector<ShardFile>& files) {
  long long t = 0, a = 0, b = 0, c = 0;
  for (const auto& f : files)
    for (const auto& l : f.text.header)
      if (l.rfind("orbits = ", 0) == 0) {
        long long ti = 0, ai = 0, bi = 0, ci = 0;
        if (std::sscanf(l.c_str(), "orbits = %lld: %lld ok, %lld short of crossings (time limit), %lld failed", &ti, &ai,
                        &bi, &ci) != 4)
          throw InvalidArgument("shard '" + f.path + "': cannot read its line '" + l + "'");
        t += ti;
        a += ai;
        b += bi;
        c += ci;
      }
  return "orbits = " + std::to_string(t) + ": " + std::to_string(a) + " ok, " + std::to_string(b) +
         " short of crossings (time limit), " + std::to_string(c) + " failed";
}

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
      if (l.rfind("shard = ", 0) != 0 && l.rfind("command: ", 0) != 0 && !is_tally_line(l)) lines.push_back(l);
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
  for (auto& f : files) verify_body(f);
  std::string first_failure;
  for (const auto& f : files)
    for (const auto& l : f.text.header)
      if (first_failure.empty() && l.rfind("first_failure = ", 0) == 0) first_failure = l;
  std::string header;
  for (const auto& l : files.front().text.header) {
    if (l.rfind("shard = ", 0) == 0 || l.rfind("first_failure = ", 0) == 0) continue;
    if (l.rfind("orbits = ", 0) == 0) {
      header += "# " + summed_tally(files) + "\n";
      if (!first_failure.empty()) header += "# " + first_failure + "\n";
      continue;
    }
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
