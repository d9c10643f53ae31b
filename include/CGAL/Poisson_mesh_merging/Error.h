// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers

#ifndef CGAL_POISSON_MESH_MERGING_ERROR_H
#define CGAL_POISSON_MESH_MERGING_ERROR_H

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// What went wrong. Every public function that can fail on user input throws `Invalid_input`
/// with one of these codes and leaves all of its inputs untouched; `INTERNAL_ERROR` alone is not
/// the input's fault.
enum class Error_code
{
  EMPTY_REGION,              ///< a region (face range) is empty
  INVALID_FACE,              ///< a face of a region is not a face of the mesh (or repeated)
  NOT_A_TRIANGLE_MESH,       ///< the mesh has a face that is not a triangle
  REGION_NOT_A_DISK,         ///< a region is not a topological disk (index: a face or vertex of it)
  FEATURE_NOT_INSIDE_ROI,    ///< a feature face is not in the region of interest (index: that face)
  FEATURE_TOUCHES_ROI_BORDER,///< the feature reaches the border of Ω0: the band is pinched (index: vertex)
  BAND_NOT_ANNULUS,          ///< the band Ω0 \ Ωf is not an annulus (index: a vertex or face of it)
  MISSING_CORRESPONDENCE,    ///< a band vertex has no corresponding point (index: that vertex)
  INVALID_CORRESPONDENCE,    ///< a corresponding point is not finite, or names no band vertex
  DEGENERATE_INPUT,          ///< too few or degenerate points / zero-area or zero-length geometry
  PARAMETERIZATION_FAILED,   ///< LSCM failed or produced a chart that is not one-to-one
  OUTSIDE_TARGET_REGION,     ///< a band vertex maps outside Ω1 (index: that vertex)
  INVALID_PARAMETER,         ///< an option has an invalid value
  IO_ERROR,                  ///< a file could not be read or written, or is malformed
  INVALID_LOOP,              ///< a loop is not the ordered border cycle of its region, or runs the wrong way (index: a loop position)
  INVALID_MESH,              ///< a mesh file or mesh is not a valid triangle mesh: a coordinate not finite or out of bounds, an index out of range, a non-manifold edge or vertex, inconsistent orientation (index: the vertex or face)
  INTERNAL_ERROR             ///< a step of the package failed on input that passed its checks: not the input's fault, please report it
};

/// \ingroup PkgPoissonMeshMergingRef
/// returns a short English description of `code`.
inline const char* get_error_message(Error_code code)
{
  switch(code) {
  case Error_code::EMPTY_REGION: return "empty region";
  case Error_code::INVALID_FACE: return "invalid or repeated face in a region";
  case Error_code::NOT_A_TRIANGLE_MESH: return "the mesh is not a triangle mesh";
  case Error_code::REGION_NOT_A_DISK: return "region is not a topological disk";
  case Error_code::FEATURE_NOT_INSIDE_ROI: return "feature face outside the region of interest";
  case Error_code::FEATURE_TOUCHES_ROI_BORDER: return "feature touches the border of the region of interest";
  case Error_code::BAND_NOT_ANNULUS: return "band (region of interest minus feature) is not an annulus";
  case Error_code::MISSING_CORRESPONDENCE: return "band vertex without a corresponding point";
  case Error_code::INVALID_CORRESPONDENCE: return "invalid corresponding point";
  case Error_code::DEGENERATE_INPUT: return "degenerate input";
  case Error_code::PARAMETERIZATION_FAILED: return "parameterization failed";
  case Error_code::OUTSIDE_TARGET_REGION: return "band vertex maps outside the target region";
  case Error_code::INVALID_PARAMETER: return "invalid parameter";
  case Error_code::IO_ERROR: return "input/output error";
  case Error_code::INVALID_LOOP: return "invalid loop";
  case Error_code::INVALID_MESH: return "invalid mesh";
  case Error_code::INTERNAL_ERROR: return "internal error";
  }
  return "unknown error";
}

/// \ingroup PkgPoissonMeshMergingRef
/// The exception thrown for bad user input: a code, the offending index (a face, vertex or point
/// index in the input's own numbering, or `no_index`) and a message that says what to change.
class Invalid_input : public std::invalid_argument
{
public:
  static constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

  Invalid_input(Error_code code, const std::string& what, std::size_t index = no_index)
    : std::invalid_argument(std::string(get_error_message(code)) + ": " + what),
      m_code(code), m_index(index)
  {}

  Error_code code() const { return m_code; }
  /// the offending index, or `no_index`
  std::size_t index() const { return m_index; }

private:
  Error_code m_code;
  std::size_t m_index;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The exception thrown when a step of the package fails on input that passed its checks: not
/// the input's fault (a bug, or a case the package does not handle yet; please report it).
/// `code()` is `Error_code::INTERNAL_ERROR`.
class Internal_error : public std::logic_error
{
public:
  explicit Internal_error(const std::string& what)
    : std::logic_error(std::string(get_error_message(Error_code::INTERNAL_ERROR)) + ": " + what)
  {}

  Error_code code() const { return Error_code::INTERNAL_ERROR; }
};

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_ERROR_H
