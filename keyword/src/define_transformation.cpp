#include "define_transformation.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <numbers>

namespace keyword::detail {
namespace {

using Vec3 = std::array<double, 3>;

AffineMap translation(const Vec3& t) {
  AffineMap m;
  m.b = t;
  return m;
}

AffineMap scaling(const Vec3& s) {
  AffineMap m;
  m.a = {s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]};
  return m;
}

// Right-handed rotation by `degrees` about the axis through `point` along `axis` (not zero).
AffineMap rotation(Vec3 axis, const Vec3& point, double degrees) {
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& c : axis) c /= norm;
  const double angle = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const auto [x, y, z] = axis;
  AffineMap r;
  r.a = {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
         t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
         t * x * z - s * y, t * y * z + s * x, t * z * z + c};
  // About `point`: move it to the origin, turn, move back.
  return translation({-point[0], -point[1], -point[2]}).then(r).then(translation(point));
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

void AffineMap::apply(double* xyz) const {
  const double x = xyz[0], y = xyz[1], z = xyz[2];
  for (int i = 0; i < 3; ++i) xyz[i] = a[3 * i] * x + a[3 * i + 1] * y + a[3 * i + 2] * z + b[i];
}

AffineMap AffineMap::then(const AffineMap& next) const {
  AffineMap m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) sum += next.a[3 * i + k] * a[3 * k + j];
      m.a[3 * i + j] = sum;
    }
    double shift = next.b[i];
    for (int k = 0; k < 3; ++k) shift += next.a[3 * i + k] * b[k];
    m.b[i] = shift;
  }
  return m;
}

bool AffineMap::is_identity() const {
  const AffineMap identity;
  return a == identity.a && b == identity.b;
}

std::optional<AffineMap> transformation_map(const KeywordBlock& block, const std::string& file,
                                            const std::string& used_by, Diagnostics& diagnostics) {
  AffineMap map;
  std::map<long long, Vec3> points;  // POINT steps, by id, for ROTATE's two-point form
  bool ok = true;
  const std::string keyword = "*" + block.name;
  for (const CardRecord& card : block.cards) {
    if (card.schema().field_index("option") < 0) continue;  // the title and TRANID cards
    const std::string option = upper(card.text("option"));
    const SourceLocation where{file, card.line(), 1};
    auto fail = [&](const std::string& field, const std::string& what) {
      diagnostics.error(where, keyword, field, what + " (used by " + used_by + ")", option);
      ok = false;
    };
    double a[7];
    for (int i = 0; i < 7; ++i) a[i] = card.real("a" + std::to_string(i + 1), 0.0);
    if (option == "TRANSL") {
      map = map.then(translation({a[0], a[1], a[2]}));
    } else if (option == "SCALE") {
      Vec3 s{};
      for (int i = 0; i < 3; ++i) {
        const std::string field = "a" + std::to_string(i + 1);
        s[static_cast<std::size_t>(i)] = card.has(field) ? a[i] : 1.0;  // blank: 1, as LS-DYNA
        if (s[static_cast<std::size_t>(i)] == 0.0) fail(field, "a scale factor of 0 collapses the model");
      }
      map = map.then(scaling(s));
    } else if (option == "POINT") {
      points[std::llround(a[0])] = {a[1], a[2], a[3]};
    } else if (option == "ROTATE") {
      const bool two_points = a[3] == 0 && a[4] == 0 && a[5] == 0 && a[6] == 0;
      if (two_points) {
        // A1, A2: ids of POINT steps listed before; A3: angle in degrees about the axis A1 -> A2.
        const auto from = points.find(std::llround(a[0])), to = points.find(std::llround(a[1]));
        if (from == points.end() || to == points.end()) {
          fail(from == points.end() ? "a1" : "a2",
               "ROTATE with A4-A7 blank takes A1, A2 as ids of POINT steps listed before it; POINT " +
                   std::to_string(std::llround(from == points.end() ? a[0] : a[1])) + " is not defined");
          continue;
        }
        const Vec3 axis{to->second[0] - from->second[0], to->second[1] - from->second[1], to->second[2] - from->second[2]};
        if (axis == Vec3{0, 0, 0}) {
          fail("a2", "ROTATE: the two POINTs coincide, so they define no axis");
          continue;
        }
        map = map.then(rotation(axis, from->second, a[2]));
      } else {
        // A1-A3: axis direction, A4-A6: a point on the axis, A7: angle in degrees.
        if (a[0] == 0 && a[1] == 0 && a[2] == 0) {
          fail("a1", "ROTATE: the axis direction A1-A3 is zero");
          continue;
        }
        map = map.then(rotation({a[0], a[1], a[2]}, {a[3], a[4], a[5]}, a[6]));
      }
    } else {
      fail("option", (option.empty() ? std::string("a blank option") : option) +
                         " is not supported by this library's *INCLUDE_TRANSFORM (supported: TRANSL, SCALE, "
                         "ROTATE, POINT)");
    }
  }
  if (!ok) return std::nullopt;
  return map;
}

}  // namespace keyword::detail
