// SPDX-License-Identifier: MIT
// tapdyn merge: join the shards of a sweep or scan into the file one run would write.
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/app/sweep.hpp"

namespace tapdyn::tools {

cli::Subcommand add_merge(CLI::App& app) {
  struct Flags {
    std::vector<std::string> inputs;
    std::string output = "-";
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("merge", "join --shard K/N outputs into the file the unsharded run writes");
  sub->footer("Example: tapdyn merge -o sweep.dat part1.dat part2.dat part3.dat");
  sub->add_option("inputs", f->inputs, "shard files (any order)")->required();
  sub->add_option("-o,--output", f->output, "merged file ('-' for stdout)")->default_str("-");
  return {sub, [f]() {
            check_writable(f->output, "output file");
            AtomicFile out(f->output);
            app::merge_shards(f->inputs, out);
            out.commit();
            if (f->output != "-") cli::inform("merge", "wrote " + f->output);
            return cli::exit_ok;
          }};
}

const Registration register_merge{"merge", 60, add_merge};

}  // namespace tapdyn::tools
