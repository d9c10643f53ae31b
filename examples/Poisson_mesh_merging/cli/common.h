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
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Poisson_mesh_merging/Error.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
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

/// `--key value` options and bare `--flag`s of one subcommand.
class Arguments
{
public:
  /// parses argv[first..argc); `flags` are the options that take no value
  Arguments(int argc, char** argv, int first, const std::set<std::string>& flags = {})
  {
    for(int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if(a.size() < 2 || a[0] != '-') throw Usage_error("unexpected argument '" + a + "'");
      if(flags.count(a)) { m_values[a] = ""; continue; }
      if(i + 1 >= argc) throw Usage_error("option " + a + " needs a value");
      if(m_values.count(a)) throw Usage_error("option " + a + " given twice");
      m_values[a] = argv[++i];
    }
  }

  bool has(const std::string& key) const { return m_values.count(key) != 0; }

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

  long get_integer(const std::string& key, long fallback, long min_value) const
  {
    if(!has(key)) return fallback;
    const std::string s = get(key);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if(s.empty() || *end != '\0' || errno == ERANGE || v < min_value)
      throw Usage_error("option " + key + " needs an integer >= " + std::to_string(min_value) +
                        ", not '" + s + "'");
    return v;
  }

  double get_double(const std::string& key, double fallback) const
  {
    if(!has(key)) return fallback;
    const std::string s = get(key);
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if(s.empty() || *end != '\0' || !std::isfinite(v))
      throw Usage_error("option " + key + " needs a number, not '" + s + "'");
    return v;
  }

  /// `--feature-proximity`: a number >= 0
  double get_proximity(double fallback) const
  {
    const double a = get_double("--feature-proximity", fallback);
    if(!(a >= 0.))
      throw Usage_error("option --feature-proximity needs a number >= 0, not '" + get("--feature-proximity") + "'");
    return a;
  }

  /// throws if an option outside `known` was given
  void check_known(const std::set<std::string>& known) const
  {
    for(const auto& kv : m_values)
      if(!known.count(kv.first)) throw Usage_error("unknown option " + kv.first);
  }

private:
  std::map<std::string, std::string> m_values;
};

/// reads a triangle mesh (OFF, OBJ, PLY); vertex and face indices are file order
inline Mesh read_mesh(const std::string& filename)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(filename, m))
    throw CGAL::Poisson_mesh_merging::Invalid_input(
      CGAL::Poisson_mesh_merging::Error_code::IO_ERROR,
      "cannot read mesh '" + filename + "' (OFF, OBJ or PLY expected)");
  if(!CGAL::is_triangle_mesh(m))
    throw CGAL::Poisson_mesh_merging::Invalid_input(
      CGAL::Poisson_mesh_merging::Error_code::NOT_A_TRIANGLE_MESH,
      "mesh '" + filename + "' has non-triangular faces; triangulate it first");
  return m;
}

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
