// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark: dual Laplacian editing (deform_region) vs CGAL's SR-ARAP
// (Surface_mesh_deformation, behind Deformation::ARAP) on geodesic disks of a Loop-subdivided
// elephant.off, the border moved by a similarity and by a similarity + a bend.
//
// usage: bench_deformation [mesh = CGAL's elephant.off] [subdivision levels = 3]
//                          [region sizes = 10000,100000] [max iterations = 50]

#include <CGAL/Poisson_mesh_merging/distortion.h>
#include <CGAL/Poisson_mesh_merging/dual_laplacian_deformation.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using vertex_descriptor = Mesh::Vertex_index;
using face_descriptor = Mesh::Face_index;

static Eigen::Vector3d E(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
static Point P(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }

// faces of the geodesic disk (Dijkstra by edge length) around `seed` holding about n vertices
static std::vector<face_descriptor> geodesic_disk(const Mesh& m, vertex_descriptor seed, std::size_t n)
{
  std::vector<double> dist(num_vertices(m));
  auto length = boost::make_function_property_map<Mesh::Edge_index>(
    [&m](Mesh::Edge_index e) { return std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m)))); });
  boost::dijkstra_shortest_paths(m, seed, boost::distance_map(boost::make_iterator_property_map(dist.begin(), get(boost::vertex_index, m)))
                                            .weight_map(length));
  std::vector<double> sorted = dist;
  std::nth_element(sorted.begin(), sorted.begin() + (std::min)(n, sorted.size() - 1), sorted.end());
  const double r = sorted[(std::min)(n, sorted.size() - 1)];
  std::vector<face_descriptor> fs;
  for(face_descriptor f : faces(m)) {
    bool in = true;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m)) in = in && dist[v.idx()] <= r;
    if(in) fs.push_back(f);
  }
  return fs;
}

struct Row
{
  std::string name, method;
  std::size_t vertices = 0;
  PMM::Deformation_result res;
  double error = -1.;  // max distance to the exact answer / diagonal (similarity case only)
  PMM::Distortion_statistics dist;
};

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(CGAL_DATA_DIR) + "/meshes/elephant.off";
  const int levels = argc > 2 ? std::atoi(argv[2]) : 3;
  std::vector<std::size_t> sizes = {10000, 100000};
  if(argc > 3) {
    sizes.clear();
    std::stringstream ss(argv[3]);
    std::string tok;
    while(std::getline(ss, tok, ',')) sizes.push_back(std::stoul(tok));
  }
  const unsigned int max_it = argc > 4 ? unsigned(std::atoi(argv[4])) : 50u;

  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(file, m) || !CGAL::is_triangle_mesh(m)) {
    std::cerr << "cannot read the triangle mesh " << file << "\n";
    return 1;
  }
  auto t0 = std::chrono::steady_clock::now();
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  std::cerr << "mesh: " << num_vertices(m) << " vertices after " << levels << " Loop subdivisions ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";

  std::vector<Row> rows;
  for(std::size_t n : sizes) {
    const std::vector<face_descriptor> fs = geodesic_disk(m, *vertices(m).begin(), n);
    std::set<vertex_descriptor> rv, border;
    std::set<face_descriptor> fset(fs.begin(), fs.end());
    for(face_descriptor f : fs)
      for(auto h : halfedges_around_face(halfedge(f, m), m)) {
        rv.insert(target(h, m));
        face_descriptor g = face(opposite(h, m), m);
        if(g == Mesh::null_face() || !fset.count(g)) { border.insert(source(h, m)); border.insert(target(h, m)); }
      }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for(vertex_descriptor v : rv) { lo = lo.cwiseMin(E(m.point(v))); hi = hi.cwiseMax(E(m.point(v))); }
    const Eigen::Vector3d c = (lo + hi) / 2.;
    const double diag = (hi - lo).norm();
    // longest axis d of the box, bend about the axis through c along a (a perpendicular to d)
    int ax = 0;
    for(int i = 1; i < 3; ++i) if(hi(i) - lo(i) > hi(ax) - lo(ax)) ax = i;
    const Eigen::Vector3d d = Eigen::Vector3d::Unit(ax), a = Eigen::Vector3d::Unit((ax + 1) % 3);
    const double half = (hi(ax) - lo(ax)) / 2.;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(40. * M_PI / 180., Eigen::Vector3d(1, 2, 2).normalized()).toRotationMatrix();
    const double s = 1.3;
    const Eigen::Vector3d t(0.5, -0.2, 1.);
    auto similarity = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(s * (R * p) + t); };
    auto bend = [&](const Eigen::Vector3d& p) {
      const double th = 0.6 * ((p - c).dot(d)) / half; // up to ~34 degrees at the ends
      return Eigen::Vector3d(c + Eigen::AngleAxisd(th, a) * (p - c));
    };

    for(int scenario = 0; scenario < 2; ++scenario) {
      std::vector<std::pair<vertex_descriptor, Point> > cons;
      for(vertex_descriptor v : border) {
        Eigen::Vector3d p = E(m.point(v));
        cons.emplace_back(v, P(scenario == 0 ? similarity(p) : similarity(bend(p))));
      }
      for(PMM::Deformation method : {PMM::Deformation::DUAL_LAPLACIAN, PMM::Deformation::ARAP}) {
        Row row;
        row.name = scenario == 0 ? "similarity" : "similarity+bend";
        row.method = method == PMM::Deformation::ARAP ? "SR-ARAP" : "dual Laplacian";
        row.vertices = rv.size();
        std::map<vertex_descriptor, Point> out;
        row.res = PMM::deform_region(
          m, fs, cons, boost::make_assoc_property_map(out),
          PMM::parameters::deformation(method,
            PMM::parameters::scale(s, CGAL::parameters::number_of_iterations(max_it))));
        if(scenario == 0) {
          double e = 0.;
          for(const auto& p : out) e = (std::max)(e, (E(p.second) - similarity(E(m.point(p.first)))).norm());
          row.error = e / (s * diag);
        }
        row.dist = PMM::measure_distortion(m, fs, boost::make_assoc_property_map(out), s);
        rows.push_back(row);
        std::cerr << "  done: " << row.name << ", " << row.method << ", " << row.vertices << " vertices\n";
      }
    }
  }

  std::printf("| region vertices | border move | deformer | preprocessing (s) | per iteration (s) | iterations | converged | last step / diag | error / diag | mean sigma1/sigma2 | max sigma1/sigma2 | mean sim. deviation |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const Row& r : rows) {
    const double per_it = r.res.number_of_iterations ? r.res.iteration_seconds / double(r.res.number_of_iterations) : 0.;
    char err[32];
    if(r.error >= 0.) std::snprintf(err, sizeof err, "%.2e", r.error); else std::snprintf(err, sizeof err, "-");
    std::printf("| %zu | %s | %s | %.3f | %.4f | %zu | %s | %.2e | %s | %.4f | %.3f | %.2e |\n", r.vertices,
                r.name.c_str(), r.method.c_str(), r.res.preprocessing_seconds, per_it,
                r.res.number_of_iterations, r.res.converged ? "yes" : "no", r.res.last_step, err,
                r.dist.mean_conformal, r.dist.max_conformal, r.dist.mean_similarity_deviation);
  }
  return 0;
}
