// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared pieces of the command-line program `poisson_mesh_merge`: argument parsing, mesh
// reading, error reporting. Each subcommand lives in its own header of this folder and exposes
// `int run_<subcommand>(const Arguments&)`.

#ifndef PMM_CLI_COMMON_H
#define PMM_CLI_COMMON_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/IO/mesh_file.h>
#include <CGAL/Poisson_mesh_merging/internal/parallel.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pmm_cli {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;

/// A usage error: printed with the subcommand's usage, exit code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// `--key value` options and bare `--flag`s of one subcommand; `--help` and `-h` are flags of all.
class Arguments
{
public:
  /// parses argv[first..argc); `flags` are the options that take no value
  Arguments(int argc, char** argv, int first, const std::set<std::string>& flags = {})
  {
    for(int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if(a.size() < 2 || a[0] != '-') throw Usage_error("unexpected argument '" + a + "'");
      if(flags.count(a) || a == "--help" || a == "-h") { m_values[a] = ""; continue; }
      if(i + 1 >= argc || !argv[i + 1][0]) throw Usage_error("option " + a + " needs a value");
      if(m_values.count(a)) throw Usage_error("option " + a + " given twice");
      m_values[a] = argv[++i];
    }
  }

  bool has(const std::string& key) const { return m_values.count(key) != 0; }
  bool wants_help() const { return has("--help") || has("-h"); }

  std::string get(const std::string& key) const
  {
    auto it = m_values.find(key);
    if(it == m_values.end()) throw Usage_error("missing required option " + key);
    return it->second;
  }
  std::string get(const std::string& key, const std::string& fallback) const
  {
    return has(key) ? get(key) : fallback;
  }

  /// an integer in [min_value, max_value]
  long get_integer(const std::string& key, long fallback, long min_value, long max_value) const
  {
    if(!has(key)) return fallback;
    const std::string s = get(key);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if(s.empty() || *end != '\0' || errno == ERANGE || v < min_value || v > max_value)
      throw Usage_error("option " + key + " needs an integer from " + std::to_string(min_value) + " to " +
                        std::to_string(max_value) + ", not '" + s + "'");
    return v;
  }

  /// one of the named values `choices` (in the order of the usage message), `fallback` when the
  /// option is not given
  template <typename Value>
  Value get_choice(const std::string& key, Value fallback,
                   const std::vector<std::pair<std::string, Value> >& choices) const
  {
    if(!has(key)) return fallback;
    const std::string s = get(key);
    std::string names;
    for(std::size_t i = 0; i < choices.size(); ++i) {
      if(choices[i].first == s) return choices[i].second;
      names += (i == 0 ? "'" : i + 1 == choices.size() ? " or '" : ", '") + choices[i].first + "'";
    }
    throw Usage_error("option " + key + " needs " + names + ", not '" + s + "'");
  }

  /// a finite number in the interval from `lo` to `hi` (`lo` excluded if `open_lo`)
  double get_number(const std::string& key, double fallback, double lo, double hi, bool open_lo = false) const
  {
    if(!has(key)) return fallback;
    return parse_number(get(key), "option " + key, lo, hi, open_lo);
  }

  /// throws if an option outside `known` (and `--help`, `-h`, `--quiet`) was given
  void check_known(const std::set<std::string>& known) const
  {
    for(const auto& kv : m_values)
      if(!known.count(kv.first) && kv.first != "--help" && kv.first != "-h" && kv.first != "--quiet")
        throw Usage_error("unknown option " + kv.first);
  }

  /// parses `s` as a finite number in [lo, hi] (or (lo, hi] if `open_lo`); `what` names it
  static double parse_number(const std::string& s, const std::string& what, double lo, double hi,
                             bool open_lo = false)
  {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    const bool ok = !s.empty() && *end == '\0' && std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
    if(!ok)
      throw Usage_error(what + " needs a number " + (open_lo ? "> " : ">= ") + json_number(lo) + " and <= " +
                        json_number(hi) + ", not '" + s + "'");
    return v;
  }

  /// JSON-like short number formatting for the messages
  static std::string json_number(double x)
  {
    std::ostringstream os;
    os << x;
    return os.str();
  }

private:
  std::map<std::string, std::string> m_values;
};

/// The largest absolute value accepted for a length or a coordinate given as an option (the
/// bound that the package puts on coordinates, see `read_triangle_mesh()`)
constexpr double max_option_magnitude = 1e50;

/// `--max-iterations`: the alternation of the optimal boundary stops at a fixed point or a cycle
/// long before this bound on any input seen; larger values only let a run go on for nothing
constexpr long max_iterations_bound = 10000;

/// reads a triangle mesh (OFF, OBJ, PLY) with the package's checks; vertex and face indices are
/// file order
/// the comma-separated items of `s` (empty items kept: "1,,2" has three)
inline std::vector<std::string> split_commas(const std::string& s)
{
  std::vector<std::string> items;
  for(std::string::size_type start = 0;;) {
    const std::string::size_type comma = s.find(',', start);
    items.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if(comma == std::string::npos) return items;
    start = comma + 1;
  }
}

/// The progress of a run on stderr: the steps that can take more than a second, with the time
/// since the program started ("[   12.3 s] deformations 3/7"); nothing with `--quiet`.
class Progress_log
{
public:
  static Progress_log& instance()
  {
    static Progress_log log;
    return log;
  }
  void set_quiet(bool quiet) { m_quiet = quiet; }
  bool quiet() const { return m_quiet; }
  void step(const std::string& what) const
  {
    if(m_quiet) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%8.1f s] ", s);
    std::cerr << stamp << what << "\n";
  }
  /// the `progress` of `merge_meshes()`: `step done/total`
  void operator()(const char* step, std::size_t done, std::size_t total) const
  {
    this->step(std::string(step) + " " + std::to_string(done) + "/" + std::to_string(total));
  }

private:
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  bool m_quiet = false;
};

/// a `progress` callable that forwards to `Progress_log::instance()`
struct Progress_to_log
{
  void operator()(const char* step, std::size_t done, std::size_t total) const
  {
    Progress_log::instance()(step, done, total);
  }
};

inline Mesh read_mesh(const std::string& filename)
{
  Progress_log::instance().step("reading " + filename);
  Mesh m;
  CGAL::Poisson_mesh_merging::IO::read_triangle_mesh(filename, m);
  return m;
}

/// the source and the target, read at the same time on up to `threads` threads (0: all cores);
/// a failure is the one that reading them in turn would report first
inline std::pair<Mesh, Mesh> read_meshes(const std::string& source, const std::string& target, unsigned threads)
{
  Progress_log::instance().step("reading " + source + " and " + target);
  std::pair<Mesh, Mesh> m;
  CGAL::Poisson_mesh_merging::internal::rethrow_first(
    CGAL::Poisson_mesh_merging::internal::run_jobs(2, threads, [&](std::size_t i) {
      CGAL::Poisson_mesh_merging::IO::read_triangle_mesh(i == 0 ? source : target, i == 0 ? m.first : m.second);
    }));
  return m;
}

/// `s` as one word for the shell: in single quotes, each quote written '\''
inline std::string shell_quoted(const std::string& s)
{
  std::string out = "'";
  for(char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// throws `Usage_error` unless `file` ends with one of `extensions` (lower case, no dot; any case)
inline void check_mesh_extension(const std::string& option, const std::string& file,
                                 const std::vector<std::string>& extensions)
{
  const std::string ext = CGAL::Poisson_mesh_merging::IO::internal::extension(file);
  std::string list;
  for(const std::string& e : extensions) {
    if(e == ext) return;
    list += (list.empty() ? "." : ", .") + e;
  }
  throw Usage_error("option " + option + " '" + file + "': the file name must end with " + list +
                    " (the format is chosen by the extension)");
}

namespace internal {
// The temporary files that exist now, removed by the signal handler of an interrupted run. A fixed
// array of fixed buffers: the handler may only call async-signal-safe functions (unlink).
constexpr int max_temporary_files = 32;
constexpr std::size_t max_temporary_path = 4096;
inline char temporary_files[max_temporary_files][max_temporary_path];
inline volatile std::sig_atomic_t number_of_temporary_files = 0;

extern "C" inline void remove_temporary_files_and_exit(int signal)
{
  for(int i = 0; i < number_of_temporary_files; ++i)
    if(temporary_files[i][0]) ::unlink(temporary_files[i]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

inline void install_signal_handlers()
{
  static bool installed = false;
  if(installed) return;
  installed = true;
  for(int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, remove_temporary_files_and_exit);
}
} // namespace internal

/// An option and its path, for the messages: {"-o", "out.off"}
using Named_path = std::pair<std::string, std::string>;

/// The files that one run writes. Before any work, the constructor refuses an output that is an
/// input or another output (the same file, however named: `std::filesystem::equivalent`) or a
/// directory, and creates a temporary file beside each output (so that an unwritable folder fails
/// at once). The run writes to `temporary(output)`; `commit()` renames every temporary file into
/// place once all are written. A failed or interrupted run removes them: no existing file is ever
/// truncated, deleted or half-written.
class Output_files
{
public:
  Output_files(const std::vector<Named_path>& inputs, const std::vector<Named_path>& outputs)
  {
    namespace fs = std::filesystem;
    std::vector<Named_path> outs;
    for(const Named_path& o : outputs)
      if(!o.second.empty()) outs.push_back(o);
    for(std::size_t i = 0; i < outs.size(); ++i) {
      const Named_path& o = outs[i];
      std::error_code ec;
      if(fs::is_directory(o.second, ec))
        throw Usage_error(o.first + " '" + o.second + "' is a directory; give a file name");
      for(const Named_path& in : inputs)
        if(same_file(in.second, o.second))
          throw Usage_error(o.first + " '" + o.second + "' is the same file as the input " + in.first + " '" +
                            in.second + "': the run would overwrite it; write the output elsewhere");
      for(std::size_t j = 0; j < i; ++j)
        if(same_file(outs[j].second, o.second))
          throw Usage_error(o.first + " '" + o.second + "' is the same file as " + outs[j].first + " '" +
                            outs[j].second + "': give each output its own file");
    }
    internal::install_signal_handlers();
    for(const Named_path& o : outs) create_temporary(o);
  }

  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;

  ~Output_files()
  {
    for(const Entry& e : m_entries)
      if(!m_committed) remove_temporary(e);
  }

  /// the temporary file to write `output` to (in its folder, with its extension)
  const std::string& temporary(const std::string& output) const
  {
    for(const Entry& e : m_entries)
      if(e.output == output) return e.temporary;
    throw std::logic_error("Output_files: '" + output + "' was not declared as an output");
  }

  /// renames every temporary file into place
  void commit()
  {
    for(const Entry& e : m_entries) {
      std::error_code ec;
      std::filesystem::rename(e.temporary, e.destination, ec);
      if(ec)
        throw CGAL::Poisson_mesh_merging::Invalid_input(
          CGAL::Poisson_mesh_merging::Error_code::IO_ERROR,
          "cannot move the written file into place as '" + e.output + "': " + ec.message());
      if(e.slot >= 0) internal::temporary_files[e.slot][0] = '\0'; // it is the output now
    }
    m_committed = true;
  }

  /// true if `a` and `b` name the same file (`b` need not exist)
  static bool same_file(const std::string& a, const std::string& b)
  {
    namespace fs = std::filesystem;
    std::error_code ea, eb, ec;
    if(fs::exists(a, ea) && fs::exists(b, eb)) return fs::equivalent(a, b, ec);
    const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ec);
    const fs::path pb = fs::weakly_canonical(fs::absolute(b, eb), ec);
    return !ec && pa == pb;
  }

private:
  struct Entry { std::string output, destination, temporary; int slot; };

  void create_temporary(const Named_path& o)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    // an existing symbolic link is written through (its target is replaced), not replaced itself
    const fs::path p = fs::is_symlink(o.second, ec) && fs::exists(o.second, ec) ? fs::canonical(o.second, ec)
                                                                               : fs::path(o.second);
    const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
    const std::string name = "." + p.filename().string() + ".pmm-" + std::to_string(::getpid()) + "-" +
                             std::to_string(m_entries.size()) + p.extension().string();
    const std::string tmp = (folder / name).string();
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if(fd < 0)
      throw CGAL::Poisson_mesh_merging::Invalid_input(
        CGAL::Poisson_mesh_merging::Error_code::IO_ERROR,
        "cannot write " + o.first + " '" + o.second + "' (" + std::strerror(errno) + " in folder '" +
          folder.string() + "')");
    ::close(fd);
    int slot = -1;
    if(tmp.size() < internal::max_temporary_path && internal::number_of_temporary_files < internal::max_temporary_files) {
      slot = internal::number_of_temporary_files;
      std::memcpy(internal::temporary_files[slot], tmp.c_str(), tmp.size() + 1);
      internal::number_of_temporary_files = slot + 1;
    }
    m_entries.push_back(Entry{o.second, p.string(), tmp, slot});
  }

  static void remove_temporary(const Entry& e)
  {
    if(e.slot >= 0) internal::temporary_files[e.slot][0] = '\0';
    ::unlink(e.temporary.c_str());
  }

  std::vector<Entry> m_entries;
  bool m_committed = false;
};

/// JSON number formatting (17 significant digits; non-finite values become null)
inline std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

template <typename Range>
std::string json_array(const Range& r)
{
  std::ostringstream os;
  os << '[';
  bool first = true;
  for(const auto& x : r) {
    os << (first ? "" : ", ") << x;
    first = false;
  }
  os << ']';
  return os.str();
}

} // namespace pmm_cli

#endif // PMM_CLI_COMMON_H
