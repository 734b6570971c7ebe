// Reader properties: a random valid file round-trips exactly through every
// format; random corruption of a valid file is either still readable or gives
// an InputError (the CLI's exit status 2 with a message), never a crash or any
// other exception. Built a second time under AddressSanitizer and UBSan
// (CTest label `sanitize`).
#include "generators.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <rapidcheck/catch.h>

#include <cstring>
#include <functional>

using namespace sdg;
using namespace sdg::proptest;

namespace {

enum class Format { xyz, ply_ascii, ply_little, ply_big, off, obj };

// A decimal with up to 12 significant digits and an exponent in [-40, 40].
rc::Gen<Rational> decimal_value() {
  return rc::gen::apply(
      [](long long mantissa, int exponent) {
        return *parse_decimal(std::to_string(mantissa) + "e" + std::to_string(exponent));
      },
      rc::gen::inRange<long long>(-999999999999LL, 1000000000000LL), rc::gen::inRange(-40, 41));
}

template <typename T>
void put(std::string& out, T value, bool big_endian) {
  char raw[sizeof value];
  std::memcpy(raw, &value, sizeof value);
  if (big_endian) std::reverse(raw, raw + sizeof value);
  out.append(raw, sizeof value);
}

std::string write(Format f, const RawMesh& m) {
  std::string s;
  auto text_vertex = [&](const Point3& p) { return to_decimal(p.x) + " " + to_decimal(p.y) + " " + to_decimal(p.z); };
  const bool binary = f == Format::ply_little || f == Format::ply_big;
  switch (f) {
    case Format::xyz:
      for (const Point3& p : m.vertices) s += text_vertex(p) + "\n";
      return s;
    case Format::off:
      s = "OFF\n" + std::to_string(m.vertices.size()) + " " + std::to_string(m.faces.size()) + " 0\n";
      for (const Point3& p : m.vertices) s += text_vertex(p) + "\n";
      for (const auto& face : m.faces) s += "3 " + std::to_string(face[0]) + " " + std::to_string(face[1]) + " " +
                                            std::to_string(face[2]) + "\n";
      return s;
    case Format::obj:
      for (const Point3& p : m.vertices) s += "v " + text_vertex(p) + "\n";
      for (const auto& face : m.faces) s += "f " + std::to_string(face[0] + 1) + " " + std::to_string(face[1] + 1) +
                                            " " + std::to_string(face[2] + 1) + "\n";
      return s;
    default:
      s = std::string("ply\nformat ") +
          (f == Format::ply_ascii ? "ascii" : f == Format::ply_little ? "binary_little_endian" : "binary_big_endian") +
          " 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
          "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(m.faces.size()) +
          "\nproperty list uchar int vertex_indices\nend_header\n";
      for (const Point3& p : m.vertices) {
        if (binary) {
          for (const Rational* c : {&p.x, &p.y, &p.z}) put(s, c->get_d(), f == Format::ply_big);
        } else {
          s += text_vertex(p) + "\n";
        }
      }
      for (const auto& face : m.faces) {
        if (binary) {
          put<std::uint8_t>(s, 3, false);
          for (std::size_t v : face) put(s, std::int32_t(v), f == Format::ply_big);
        } else {
          s += "3 " + std::to_string(face[0]) + " " + std::to_string(face[1]) + " " + std::to_string(face[2]) + "\n";
        }
      }
      return s;
  }
}

RawMesh read(Format f, const std::string& bytes) {
  switch (f) {
    case Format::xyz: return read_xyz("p.xyz", bytes);
    case Format::off: return read_off("p.off", bytes);
    case Format::obj: return read_obj("p.obj", bytes);
    default: return read_ply("p.ply", bytes);
  }
}

rc::Gen<Format> format() {
  return rc::gen::element(Format::xyz, Format::ply_ascii, Format::ply_little, Format::ply_big, Format::off,
                          Format::obj);
}

RawMesh random_mesh(bool binary_doubles) {
  RawMesh m;
  const auto n = *rc::gen::inRange<std::size_t>(3, 40);
  for (std::size_t i = 0; i < n; ++i) {
    Point3 p{*decimal_value(), *decimal_value(), *decimal_value()};
    if (binary_doubles) p = {Rational(p.x.get_d()), Rational(p.y.get_d()), Rational(p.z.get_d())};
    m.vertices.push_back(p);
  }
  const auto f = *rc::gen::inRange<std::size_t>(0, 20);
  for (std::size_t k = 0; k < f; ++k) {
    const auto i = *rc::gen::inRange<std::size_t>(0, n);
    m.faces.push_back({i, (i + 1) % n, (i + 2) % n});
  }
  return m;
}

}  // namespace

TEST_CASE("reader properties", "[proptest][readers]") {
  rc::prop("a random valid file round-trips exactly", [] {
    const Format f = *format();
    const bool binary = f == Format::ply_little || f == Format::ply_big;
    RawMesh m = random_mesh(binary);
    if (f == Format::xyz) m.faces.clear();
    const RawMesh back = read(f, write(f, m));
    RC_ASSERT(back.vertices.size() == m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) RC_ASSERT(back.vertices[i] == m.vertices[i]);
    RC_ASSERT(back.faces == m.faces);
  });

  rc::prop("random corruption is read or rejected with an InputError, nothing else", [] {
    const Format f = *format();
    std::string bytes = write(f, random_mesh(false));
    const auto edits = *rc::gen::inRange(1, 6);
    for (int k = 0; k < edits && !bytes.empty(); ++k) {
      const auto at = *rc::gen::inRange<std::size_t>(0, bytes.size());
      switch (*rc::gen::inRange(0, 4)) {
        case 0: bytes[at] = *rc::gen::arbitrary<char>(); break;                          // overwrite a byte
        case 1: bytes.erase(at, *rc::gen::inRange<std::size_t>(1, 16)); break;           // delete a stretch
        case 2: bytes.insert(at, *rc::gen::container<std::string>(rc::gen::arbitrary<char>())); break;
        default: bytes.resize(at); break;                                                // truncate
      }
    }
    try {
      read(f, bytes);
    } catch (const InputError& e) {
      RC_ASSERT(std::strlen(e.what()) > 0);
    }
  });
}
