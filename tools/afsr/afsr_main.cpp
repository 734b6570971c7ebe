// sdg-afsr POINTS OUT.off: reconstructs a surface from a point set with CGAL's
// Advancing Front Surface Reconstruction (default parameters) and writes an
// OFF mesh whose vertices are the input points in input order, written with
// their exact input coordinates, so that `sdg verify OUT.off --points POINTS`
// can certify another tool's result (docs/spec/certificate.md). AFSR itself
// works on the nearest doubles; the checker judges the exact mesh.
#include "sdg/io/decimal.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <fstream>
#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: sdg-afsr POINTS OUT.off\n";
    return 2;
  }
  try {
    const sdg::RawMesh input = sdg::read_mesh_file(argv[1]);
    std::vector<CGAL::Epick::Point_3> points;
    points.reserve(input.vertices.size());
    for (const sdg::Point3& p : input.vertices) points.emplace_back(p.x.get_d(), p.y.get_d(), p.z.get_d());
    std::vector<std::array<std::size_t, 3>> facets;
    CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(), std::back_inserter(facets));
    std::ofstream out(argv[2]);
    out << "OFF\n" << input.vertices.size() << ' ' << facets.size() << " 0\n";
    for (const sdg::Point3& p : input.vertices)
      out << sdg::to_decimal(p.x) << ' ' << sdg::to_decimal(p.y) << ' ' << sdg::to_decimal(p.z) << '\n';
    for (const auto& f : facets) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    if (!out) {
      std::cerr << "sdg-afsr: cannot write " << argv[2] << '\n';
      return 2;
    }
    std::cout << facets.size() << " facets from " << points.size() << " points\n";
    return 0;
  } catch (const sdg::InputError& e) {
    std::cerr << "sdg-afsr: error: " << e.what() << '\n';
    return 2;
  }
}
