// SPDX-License-Identifier: MIT
#include "tapdyn/usersys/model.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

extern char** environ;

namespace tapdyn::usersys {

std::string_view to_string(Backend b) {
  switch (b) {
    case Backend::automatic: return "auto";
    case Backend::compiled: return "compiled";
    case Backend::interpreted: return "interpreted";
  }
  return "?";
}

Backend parse_backend(std::string_view text, std::string_view what) {
  if (text == "auto") return Backend::automatic;
  if (text == "compiled") return Backend::compiled;
  if (text == "interpreted") return Backend::interpreted;
  throw InvalidArgument(std::string(what) + " = '" + std::string(text) + "'; must be auto, compiled or interpreted");
}

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("TAPDYN_CACHE_DIR"); d != nullptr && *d != '\0') return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x == '/') return std::filesystem::path(x) / "tapdyn";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h == '/') return std::filesystem::path(h) / ".cache" / "tapdyn";
  return std::filesystem::temp_directory_path() / ("tapdyn-cache-" + std::to_string(getuid()));
}

namespace {

using Kernel = void (*)(const double*, const double*, double, double*);


// The helpers of the generated code: textually the same semantics as usersys::apply.
constexpr const char* prelude = R"(#include <cmath>
#include <limits>
namespace {
inline double td_mod(double a, double b) {
  double r = std::fmod(a, b);
  if (r < 0.0) r += b;
  if (r >= b) r = 0.0;
  return r;
}
inline double td_min(double a, double b) { return b < a ? b : a; }
inline double td_max(double a, double b) { return a < b ? b : a; }
inline double td_sign(double a) { return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0); }
inline double td_heav(double a) { return a >= 0.0 ? 1.0 : 0.0; }
inline double td_not(double a) { return a == 0.0 ? 1.0 : 0.0; }
}  // namespace
)";

void emit_function(std::ostringstream& os, const char* name, const std::vector<NodePtr>& aux,
                   const std::vector<NodePtr>& outputs) {
  os << "extern \"C\" void " << name << "(const double* x, const double* p, double t, double* out) {\n";
  os << "  (void)x; (void)p; (void)t;\n";
  if (!aux.empty()) {
    os << "  double a[" << aux.size() << "];\n";
    for (std::size_t k = 0; k < aux.size(); ++k) os << "  a[" << k << "] = " << to_cpp(aux[k]) << ";\n";
  }
  for (std::size_t k = 0; k < outputs.size(); ++k) os << "  out[" << k << "] = " << to_cpp(outputs[k]) << ";\n";
  os << "}\n";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    // Only checked identifiers reach the generated text (in comments).
    s += (i ? ", " : "") + (is_identifier(names[i]) ? names[i] : std::string("?"));
  }
  return s;
}

/// Runs argv (no shell) with stdout/stderr to `log`; returns the exit status or -1 if it
/// could not be started.
int spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (!WIFEXITED(status)) return -1;
  const int code = WEXITSTATUS(status);
  return code == 127 ? -1 : code;  // 127: exec failed in the child
}

std::string first_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line, all;
  while (std::getline(in, line)) {
    if (line.find("error") != std::string::npos) return line;
    if (all.empty()) all = line;
  }
  return all;
}

std::string compiler_name(const BuildOptions& o) {
  if (!o.compiler.empty()) return o.compiler;
  if (const char* c = std::getenv("TAPDYN_CXX"); c != nullptr && *c != '\0') return c;
  if (const char* c = std::getenv("CXX"); c != nullptr && *c != '\0') return c;
  return "c++";
}

/// Identity of the compiler program for the cache key: its resolved path, size and mtime
/// (a stat, not a process: an upgraded compiler changes these).
std::string compiler_identity(const std::string& name) {
  std::string path = name;
  if (name.find('/') == std::string::npos) {
    const char* env_path = std::getenv("PATH");
    std::string_view dirs = env_path != nullptr ? env_path : "/usr/bin:/bin";
    while (!dirs.empty()) {
      const std::size_t c = dirs.find(':');
      const std::filesystem::path cand = std::filesystem::path(std::string(dirs.substr(0, c))) / name;
      if (access(cand.c_str(), X_OK) == 0) {
        path = cand.string();
        break;
      }
      if (c == std::string_view::npos) break;
      dirs.remove_prefix(c + 1);
    }
  }
  std::error_code ec;
  const std::filesystem::path canon = std::filesystem::canonical(path, ec);
  struct stat st {};
  if (ec || stat(canon.c_str(), &st) != 0) return "";  // not found
  return canon.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtime);
}

}  // namespace

std::string generate_source(const SystemSpec& s, const Derivatives& d, const std::string& key) {
  std::ostringstream os;
  os << "// Generated by tapdyn usersys code generator " << generator_version << "; cache key " << key << ".\n";
  os << "// Only indices, numbers and checked identifiers (in comments) come from the equation file.\n";
  std::vector<std::string> vn, pn;
  for (const auto& v : s.variables) vn.push_back(v.name);
  for (const auto& p : s.parameters) pn.push_back(p.name);
  os << "// x = (" << join_names(vn) << ")\n// p = (" << join_names(pn) << ")\n// a = (" << join_names(s.aux_names)
     << ")\n";
  os << prelude;
  os << "extern \"C\" int tapdyn_usersys_abi() { return " << generator_version << "; }\n";
  os << "extern \"C\" const char* tapdyn_usersys_key() { return \"" << key << "\"; }\n";
  emit_function(os, "tapdyn_usersys_f", s.aux, s.equations);
  emit_function(os, "tapdyn_usersys_jx", {}, d.jx);
  emit_function(os, "tapdyn_usersys_jp", {}, d.jp);
  emit_function(os, "tapdyn_usersys_jt", {}, d.jt);
  return os.str();
}

struct Model::Impl {
  SystemSpec spec;
  Derivatives deriv;
  BuildInfo info;
  Program f_prog, jx_prog, jp_prog, jt_prog, piece_prog, domain_prog;
  Kernel f = nullptr, jx = nullptr, jp = nullptr, jt = nullptr;
  void* handle = nullptr;
  ~Impl() {
    if (handle != nullptr) dlclose(handle);
  }
};

namespace {

/// The branch indicators of every piecewise construct, for Model::piece.
std::vector<NodePtr> branch_indicators(const SystemSpec& s) {
  std::vector<NodePtr> out;
  const auto collect = [&](const NodePtr& e) {
    std::function<void(const NodePtr&)> walk = [&](const NodePtr& n) {
      switch (n->op) {
        case Op::lt: case Op::le: case Op::gt: case Op::ge: case Op::eq: case Op::ne: out.push_back(n); break;
        case Op::mod: out.push_back(make_node(Op::floor, {make_node(Op::div, {n->args[0], n->args[1]})})); break;
        case Op::abs: case Op::sign: case Op::heav: out.push_back(make_node(Op::sign, {n->args[0]})); break;
        case Op::floor: case Op::ceil: out.push_back(n); break;
        case Op::min: case Op::max: out.push_back(make_node(Op::lt, {n->args[0], n->args[1]})); break;
        default: break;
      }
      for (const auto& a : n->args) walk(a);
    };
    walk(e);
  };
  for (const auto& a : s.aux) collect(a);
  for (const auto& e : s.equations) collect(e);
  return out;
}

void load_compiled(Model::Impl& m, const BuildOptions& o) {
  const std::string cxx = compiler_name(o);
  const std::string ident = compiler_identity(cxx);
  std::string why;
  if (ident.empty()) {
    why = "no compiler '" + cxx + "' in PATH";
  } else {
    // Key: the file's bytes, its format, the generator version, the compiler and the flags.
    // (Not the generated text: GiNaC's term order depends on symbol serials, so the text of a
    // derivative may differ between processes while being the same expression.)
    const std::string key = fnv1a_hex(m.spec.content_hash + "\n" + m.spec.format + "\n" + ident + "\n" +
                                      generated_code_flags + "\n" + std::to_string(generator_version));
    m.info.key = key;
    const std::string source = generate_source(m.spec, m.deriv, key);
    const std::filesystem::path dir = (o.cache_dir.empty() ? default_cache_dir() : o.cache_dir) / "usersys";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw IoError("usersys cache directory " + dir.string() + ": " + ec.message() + " (set TAPDYN_CACHE_DIR)");
    const std::filesystem::path so = dir / (key + ".so");
    m.info.object_path = so.string();
    if (!std::filesystem::exists(so)) {
      // Compile into unique temporaries, then rename: concurrent runs each produce a whole
      // object and the last rename wins (both are the same code); readers never see a partial file.
      std::random_device rd;
      const std::string tag = key + "." + std::to_string(getpid()) + "." + std::to_string(rd());
      const std::filesystem::path src = dir / (tag + ".cpp"), tmp = dir / (tag + ".so.tmp"), log = dir / (tag + ".log");
      {
        std::ofstream out(src, std::ios::binary);
        out << source;
        if (!out) throw IoError("usersys cache: cannot write " + src.string());
      }
      std::vector<std::string> argv{cxx};
      std::istringstream flags(generated_code_flags);
      for (std::string f; flags >> f;) argv.push_back(f);
      argv.insert(argv.end(), {"-o", tmp.string(), src.string()});
      const auto t0 = std::chrono::steady_clock::now();
      const int rc = spawn(argv, log);
      m.info.compile_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (rc != 0) {
        why = rc < 0 ? "compiler '" + cxx + "' could not be run" : "compiler '" + cxx + "' failed: " + first_line(log);
        std::filesystem::remove(tmp, ec);
      } else {
        std::filesystem::rename(tmp, so, ec);
        if (ec) why = "cannot store " + so.string() + ": " + ec.message();
        // Keep the source beside the object (for reading), by the same rename discipline.
        std::filesystem::rename(src, dir / (key + ".cpp"), ec);
      }
      std::filesystem::remove(src, ec);
      std::filesystem::remove(log, ec);
    } else {
      m.info.cache_hit = true;
    }
    if (why.empty()) {
      void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (h == nullptr) {
        why = std::string("dlopen failed: ") + dlerror();
      } else {
        const auto sym = [&](const char* n) { return dlsym(h, n); };
        auto abi = reinterpret_cast<int (*)()>(sym("tapdyn_usersys_abi"));
        auto k = reinterpret_cast<const char* (*)()>(sym("tapdyn_usersys_key"));
        m.f = reinterpret_cast<Kernel>(sym("tapdyn_usersys_f"));
        m.jx = reinterpret_cast<Kernel>(sym("tapdyn_usersys_jx"));
        m.jp = reinterpret_cast<Kernel>(sym("tapdyn_usersys_jp"));
        m.jt = reinterpret_cast<Kernel>(sym("tapdyn_usersys_jt"));
        if (abi == nullptr || k == nullptr || m.f == nullptr || m.jx == nullptr || m.jp == nullptr || m.jt == nullptr ||
            abi() != generator_version || std::string(k()) != key) {
          dlclose(h);
          m.f = m.jx = m.jp = m.jt = nullptr;
          why = "cached object " + so.string() + " does not match (delete it)";
        } else {
          m.handle = h;
          m.info.backend = Backend::compiled;
          return;
        }
      }
    }
  }
  if (o.backend == Backend::compiled) throw InvalidArgument("usersys: cannot compile " + m.spec.file + ": " + why);
  m.info.backend = Backend::interpreted;
  m.info.note = why + "; using the interpreter";
}

}  // namespace

std::shared_ptr<const Model> make_model(SystemSpec spec, const BuildOptions& options) {
  auto impl = std::make_unique<Model::Impl>();
  impl->spec = std::move(spec);
  impl->deriv = derive(impl->spec);
  impl->f_prog = compile_program(impl->spec.aux, impl->spec.equations);
  impl->jx_prog = compile_program({}, impl->deriv.jx);
  impl->jp_prog = compile_program({}, impl->deriv.jp);
  impl->jt_prog = compile_program({}, impl->deriv.jt);
  impl->piece_prog = compile_program(impl->spec.aux, branch_indicators(impl->spec));
  std::vector<NodePtr> dom;
  for (const auto& v : impl->spec.variables) {
    dom.push_back(v.period ? v.period : make_number(0.0));
    dom.push_back(v.offset ? v.offset : make_number(0.0));
  }
  dom.push_back(impl->spec.forcing_period ? impl->spec.forcing_period
                                          : make_number(std::numeric_limits<double>::quiet_NaN()));
  impl->domain_prog = compile_program({}, dom);
  BuildOptions o = options;
  if (o.backend == Backend::automatic)
    if (const char* b = std::getenv("TAPDYN_USERSYS_BACKEND"); b != nullptr && *b != '\0')
      o.backend = parse_backend(b, "TAPDYN_USERSYS_BACKEND");
  if (o.backend == Backend::interpreted) {
    impl->info.backend = Backend::interpreted;
    impl->info.note = "interpreter requested";
  } else {
    load_compiled(*impl, o);
  }
  return std::make_shared<const Model>(std::move(impl));
}

std::shared_ptr<const Model> load_model(const std::filesystem::path& path, const BuildOptions& o) {
  return make_model(load_system_file(path), o);
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;
const SystemSpec& Model::spec() const { return impl_->spec; }
const Derivatives& Model::derivatives() const { return impl_->deriv; }
const BuildInfo& Model::build() const { return impl_->info; }
int Model::dimension() const { return impl_->deriv.n; }
int Model::parameter_count() const { return impl_->deriv.m; }

namespace {
constexpr std::size_t max_aux_stack = 256;
void interpret(const Program& prog, const double* x, const double* p, double t, double* out) {
  if (prog.aux.size() <= max_aux_stack) {
    double a[max_aux_stack];
    run(prog, x, p, t, a, out);
  } else {
    std::vector<double> a(prog.aux.size());
    run(prog, x, p, t, a.data(), out);
  }
}
}  // namespace

void Model::f(const double* x, const double* p, double t, double* out) const {
  if (impl_->f != nullptr) impl_->f(x, p, t, out);
  else interpret(impl_->f_prog, x, p, t, out);
}
void Model::jacobian(const double* x, const double* p, double t, double* out) const {
  if (impl_->jx != nullptr) impl_->jx(x, p, t, out);
  else interpret(impl_->jx_prog, x, p, t, out);
}
void Model::parameter_jacobian(const double* x, const double* p, double t, double* out) const {
  if (impl_->jp != nullptr) impl_->jp(x, p, t, out);
  else interpret(impl_->jp_prog, x, p, t, out);
}
void Model::time_derivative(const double* x, const double* p, double t, double* out) const {
  if (impl_->jt != nullptr) impl_->jt(x, p, t, out);
  else interpret(impl_->jt_prog, x, p, t, out);
}
long long Model::piece(const double* x, const double* p, double t) const {
  const std::size_t k = impl_->piece_prog.outputs.size();
  if (k == 0) return 0;
  std::vector<double> v(k);
  interpret(impl_->piece_prog, x, p, t, v.data());
  // FNV-1a over the indicator values (integers or 0/1/-1 by construction).
  std::uint64_t h = 14695981039346656037ull;
  for (double d : v) {
    const auto q = static_cast<long long>(std::isfinite(d) ? d : 0.0);
    for (int b = 0; b < 8; ++b) {
      h ^= static_cast<std::uint64_t>(q >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return static_cast<long long>(h >> 1);
}
void Model::domains(const double* p, double* periods, double* offsets) const {
  // Outputs 2i, 2i+1: period and offset of variable i; last: the forcing period.
  for (int i = 0; i < dimension(); ++i) {
    const auto& per = impl_->domain_prog.outputs[static_cast<std::size_t>(2 * i)];
    const auto& off = impl_->domain_prog.outputs[static_cast<std::size_t>(2 * i + 1)];
    Program one;
    one.max_depth = impl_->domain_prog.max_depth;
    double v = 0.0;
    // Single-instruction programs (a number or a parameter) are the common case: no interpreter.
    const auto eval = [&](const std::vector<Program::Instr>& code) {
      if (code.size() == 1 && code[0].op == Op::number) return code[0].value;
      if (code.size() == 1 && code[0].op == Op::parameter) return p[code[0].index];
      one.outputs.assign(1, code);
      run(one, nullptr, p, 0.0, nullptr, &v);
      return v;
    };
    periods[i] = eval(per);
    offsets[i] = eval(off);
  }
}
bool Model::domains_depend_on_parameters() const {
  for (const auto& v : impl_->spec.variables) {
    bool dep = false;
    for (const auto& e : {v.period, v.offset})
      if (e) for_each_node(e, [&](const Node& n) { dep = dep || n.op == Op::parameter; });
    if (dep) return true;
  }
  return false;
}
RuntimeSystem::Kernel Model::f_kernel() const { return impl_->f; }
RuntimeSystem::Kernel Model::jacobian_kernel() const { return impl_->jx; }
double Model::forcing_period(const double* p) const {
  std::vector<double> v(impl_->domain_prog.outputs.size());
  interpret(impl_->domain_prog, nullptr, p, 0.0, v.data());
  return v.back();
}

}  // namespace tapdyn::usersys
