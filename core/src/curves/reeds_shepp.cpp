// Reeds–Shepp formulas 8.1–8.11 (Reeds & Shepp 1990, §8; LaValle 2006, §15.3.2), solved in the frame of the
// start pose with lengths divided by the turning radius. The word names follow the paper: L/S/R = left, straight,
// right; + forward, − reverse; "u" marks arcs of equal length. Each formula is derived in its comment from the
// end-pose equation written with complex numbers (x + iy), which is where every angle below comes from.
#include "quadsteer/curves/reeds_shepp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quadsteer::rs {
namespace {

constexpr double kHalfPi = kPi / 2;

// --- Tolerances, in units of the turning radius (docs/reeds-shepp.md explains the choices) -------------------
// A squared centre distance this far outside a formula's domain still counts as inside, with the root's
// argument clamped: |d|² carries rounding of ~1e-15, and the clamped path misses the goal by < 1e-12.
constexpr double kDomainSlack = 1e-12;
// Two circle centres this close count as coincident: the line between them then has no direction to compute.
constexpr double kCoincident = 1e-12;
// all_candidates: a segment this far on the wrong side of its word's sign still belongs to the word (set to 0).
constexpr double kSignSlack = 1e-12;
// shortest(): segments this short are dropped (the end pose moves by less than 5e-12·R).
constexpr double kNegligible = 1e-12;

/// Wraps into [−π, π] without branches (they mispredict on random angles): adding and subtracting 1.5·2⁵²
/// rounds a/2π to the nearest whole turn. ±π are the same arc end, so either sign is fine at the boundary.
double wrap(double a) {
  constexpr double kRoundToInteger = 6755399441055744.0;
  const double turns = (a * (1.0 / kTwoPi) + kRoundToInteger) - kRoundToInteger;
  return a - turns * kTwoPi;
}

/// The goal in the start frame with lengths divided by the radius: the start is at the origin heading +x.
struct Goal {
  double x, y, phi, sin_phi, cos_phi;
};

// The symmetries of §8, as maps of the goal; a path P for the image gives the original's path by the same map
// applied to P (each map is its own inverse).
Goal time_flipped(const Goal& g) { return {-g.x, g.y, -g.phi, -g.sin_phi, g.cos_phi}; }  // P: negate lengths
Goal reflected(const Goal& g) { return {g.x, -g.y, -g.phi, -g.sin_phi, g.cos_phi}; }     // P: swap L and R
Goal backwards(const Goal& g) {  // P: reverse the segment order (the path driven from the goal, time-flipped)
  return {g.x * g.cos_phi + g.y * g.sin_phi, g.x * g.sin_phi - g.y * g.cos_phi, g.phi, g.sin_phi, g.cos_phi};
}

/// The vector between the centres of two unit turning circles, with what the tangent formulas need.
struct CentreLink {
  double dist_sq = 0.0, dist = 0.0;
  double angle = 0.0;         // of the vector, any representative (the images' shortcuts leave it unwrapped)
  bool coincident = false;    // dist < kCoincident: `angle` is meaningless
  bool crossing = false;      // dist ≥ 2: the circles have a crossing common tangent
  double tangent = 0.0;       // its length between the touching points, √(dist² − 4)
  double tangent_turn = 0.0;  // the angle from the centre line to it, atan2(2, tangent)
};

/// atan2(dy, dx) given the length: one asin (a quarter of atan2's cost here), taken where its argument stays
/// below 1/√2 so it is as well conditioned as atan2 (they agree to 5e-16). Not wrapped: in [−3π/4, 5π/4].
double direction_angle(double dx, double dy, double length) {
  if (!(length > 0.0)) return 0.0;
  if (std::fabs(dx) >= std::fabs(dy)) {
    const double a = portable::asin(dy / length);
    return dx >= 0.0 ? a : kPi - a;
  }
  return std::copysign(kHalfPi - portable::asin(dx / length), dy);
}

CentreLink make_link(double dx, double dy) {
  CentreLink link;
  link.dist_sq = dx * dx + dy * dy;
  link.dist = std::sqrt(link.dist_sq);
  link.angle = direction_angle(dx, dy, link.dist);
  link.coincident = link.dist < kCoincident;
  link.crossing = link.dist_sq >= 4.0 - kDomainSlack;
  if (link.crossing) {
    link.tangent = std::sqrt(std::max(0.0, link.dist_sq - 4.0));
    // atan2(2, tangent), by the cheaper acos/asin each where it is well conditioned (its argument away from 1).
    link.tangent_turn = link.dist_sq < 8.0 ? portable::acos(link.tangent / link.dist) : portable::asin(2.0 / link.dist);
  }
  return link;
}

/// The same link pointing at `angle`, left unwrapped: every formula wraps what it derives from it.
CentreLink turned_to(CentreLink link, double angle) {
  link.angle = angle;
  return link;
}

/// One symmetric image of the goal, seen through the two centre links every formula uses:
/// left_left  from the start's left-circle centre (0, 1) to the goal's left-circle centre (x − sinφ, y + cosφ);
/// left_right from (0, 1) to the goal's right-circle centre (x + sinφ, y − cosφ).
struct Image {
  double phi = 0.0;
  CentreLink left_left, left_right;
};

Image direct_image(const Goal& g) {
  return {g.phi, make_link(g.x - g.sin_phi, g.y - 1.0 + g.cos_phi),
          make_link(g.x + g.sin_phi, g.y - 1.0 - g.cos_phi)};
}

// Shortcuts for shortest(): the other images' links follow from two direct ones by exact identities, which
// saves their square roots and inverse trigonometric calls.
// Time flip (x → −x) mirrors both links: angle → π − angle.
Image time_flipped(const Image& h) {
  return {-h.phi, turned_to(h.left_left, kPi - h.left_left.angle),
          turned_to(h.left_right, kPi - h.left_right.angle)};
}
// Backwards: expanding the definitions, left_left(bk h) is left_left(h) reflected by [[c, s], [s, −c]]
// (angle → φ − angle) and left_right(bk h) is left_right(rf h) rotated by φ (angle → φ + angle).
Image backwards_image(const Image& h, const Image& h_reflected) {
  return {h.phi, turned_to(h.left_left, h.phi - h.left_left.angle),
          turned_to(h_reflected.left_right, h.phi + h_reflected.left_right.angle)};
}

/// The base words the formulas solve, in the paper's numbering; every other word is a symmetric image of one.
enum class BaseWord : std::uint8_t {
  lsl,    // 8.1  L+S+L+
  lsr,    // 8.2  L+S+R+
  lrl,    // 8.3/8.4  L+R−L±
  lrlr1,  // 8.7  L+R+u L−u R−
  lrlr2,  // 8.8  L+R−u L−u R+
  lrsl,   // 8.9  L+R−(π/2) S−L−
  lrsr,   // 8.10 L+R−(π/2) S−R−
  lrslr,  // 8.11 L+R−(π/2) S−L−(π/2) R+
};

struct WordShape {
  int count;
  std::array<Steer, 5> steer;
  std::array<int, 5> sign;  // the word's direction per segment: +1, −1, or 0 where either is the word
};

constexpr Steer L = Steer::left, S = Steer::straight, R = Steer::right;
constexpr std::array<WordShape, 8> kShapes{{
    {3, {L, S, L}, {+1, +1, +1}},
    {3, {L, S, R}, {+1, +1, +1}},
    {3, {L, R, L}, {+1, -1, 0}},
    {4, {L, R, L, R}, {+1, +1, -1, -1}},
    {4, {L, R, L, R}, {+1, -1, -1, +1}},
    {4, {L, R, S, L}, {+1, -1, -1, -1}},
    {4, {L, R, S, R}, {+1, -1, -1, -1}},
    {5, {L, R, S, L, R}, {+1, -1, -1, -1, +1}},
}};

struct Symmetry {
  bool time_flip = false, reflect = false, backwards = false;
};

/// One solution of one formula for one image: signed lengths in radius units, unused entries 0.
struct Candidate {
  BaseWord word = BaseWord::lsl;
  Symmetry symmetry;
  std::array<double, 5> lengths{};
};

double total_length(const std::array<double, 5>& l) {
  return std::fabs(l[0]) + std::fabs(l[1]) + std::fabs(l[2]) + std::fabs(l[3]) + std::fabs(l[4]);
}

/// The first arc t = angle + offset. When the centres coincide the centre line has no direction, every t gives
/// an exact path, and the shortest one splits the turn `shared` that the first and last arcs make together evenly.
double first_arc(const CentreLink& link, double offset, double shared) {
  return link.coincident ? 0.5 * wrap(shared) : wrap(link.angle + offset);
}

// The search calls the formulas 44 times per query from a few places; GCC would keep them out of line, which
// costs about a tenth of distance()'s time. GCC and Clang (Emscripten) both take the attribute.
#define QUADSTEER_RS_INLINE [[gnu::always_inline]] inline

// --- The formulas ------------------------------------------------------------------------------------------
// With points written x + iy, each word's end-pose equation reduces to "centre link = e^{it}·w(u)": |w(u)| = |d|
// gives the middle length u, the argument the first arc t, and the heading equation the last arc v.
// Each formula reports its solution whatever the signs come out as: every one is an exact path to the goal,
// so keeping them can never undercut the optimum, and a sign rounded the wrong way at a word's boundary
// cannot lose a path. Only all_candidates() asks which of the 48 words a solution is.

// 8.1 LSL: left_left = u·e^{it}; heading t + v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lsl(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& a = im.left_left;
  const double t = first_arc(a, 0.0, im.phi);
  keep({BaseWord::lsl, sym, {t, a.dist, wrap(im.phi - t)}});
}

// 8.2 LSR: left_right = e^{it}(u − 2i), so |d|² = u² + 4 and t = angle + atan2(2, u); heading t − v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lsr(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& b = im.left_right;
  if (!b.crossing) return;
  const double t = wrap(b.angle + b.tangent_turn);
  keep({BaseWord::lsr, sym, {t, b.tangent, wrap(t - im.phi)}});
}

// 8.3/8.4 LRL: left_left = −2i·e^{it}(1 − e^{−iu}), so |d| = 4|sin(u/2)|, u = −2·asin(|d|/4) (the middle arc
// of at most a half turn) and t = angle + u/2 + π; heading t − u + v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrl(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& a = im.left_left;
  if (a.dist_sq > 16.0 + kDomainSlack) return;
  const double u = -2.0 * portable::asin(std::min(1.0, 0.25 * a.dist));
  const double t = first_arc(a, 0.5 * u + kPi, im.phi + u);
  keep({BaseWord::lrl, sym, {t, u, wrap(im.phi - t + u)}});
}

// 8.7 L+R+u L−u R−: left_right = −2i·e^{it}(1 − e^{−iu} + e^{−2iu}) = −2i·e^{i(t−u)}(2cos u − 1), so
// cos u = (2 + |d|)/4 and t = angle + π/2 + u; heading t − 2u − v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrlr_cusp_between_equal_arcs(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& b = im.left_right;
  if (b.dist_sq > 4.0 + kDomainSlack) return;
  const double u = portable::acos(std::min(1.0, 0.25 * (2.0 + b.dist)));
  const double t = first_arc(b, kHalfPi + u, 2.0 * u + im.phi);
  keep({BaseWord::lrlr1, sym, {t, u, -u, wrap(t - 2.0 * u - im.phi)}});
}

// 8.8 L+R−u L−u R+: left_right = −2i·e^{it}(2 − e^{−iu}), so cos u = (20 − |d|²)/16 (u ∈ [−π/2, 0]) and
// t = angle + π/2 − atan2(sin u, 2 − cos u); heading t − v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrlr_cusps_around_equal_arcs(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& b = im.left_right;
  if (b.dist_sq < 4.0 - kDomainSlack || b.dist_sq > 20.0 + kDomainSlack) return;
  const double cos_u = std::clamp((20.0 - b.dist_sq) / 16.0, 0.0, 1.0);
  const double sin_u = -std::sqrt(1.0 - cos_u * cos_u);
  const double u = -portable::acos(cos_u);
  const double t = wrap(b.angle + kHalfPi - portable::atan2(sin_u, 2.0 - cos_u));
  keep({BaseWord::lrlr2, sym, {t, u, u, wrap(t - im.phi)}});
}

// 8.9 L+R−(π/2) S−L−: left_left = e^{it}(−2 + i(u − 2)), so u = 2 − √(|d|² − 4) and
// t = angle + atan2(√(|d|² − 4), −2) = angle + π/2 + atan2(2, √(|d|² − 4)); heading t + π/2 + v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrsl(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& a = im.left_left;
  if (!a.crossing) return;
  const double t = wrap(a.angle + kHalfPi + a.tangent_turn);
  keep({BaseWord::lrsl, sym, {t, -kHalfPi, 2.0 - a.tangent, wrap(im.phi - kHalfPi - t)}});
}

// 8.10 L+R−(π/2) S−R−: left_right = −i·e^{it}(2 − u), so u = 2 − |d| and t = angle + π/2;
// heading t + π/2 − v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrsr(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& b = im.left_right;
  const double t = first_arc(b, kHalfPi, im.phi - kHalfPi);
  keep({BaseWord::lrsr, sym, {t, -kHalfPi, 2.0 - b.dist, wrap(t + kHalfPi - im.phi)}});
}

// 8.11 L+R−(π/2) S−L−(π/2) R+: left_right = e^{it}(−2 + i(u − 4)), so u = 4 − √(|d|² − 4) and
// t = angle + π/2 + atan2(2, √(|d|² − 4)); heading t − v = φ.
template <class Keep>
QUADSTEER_RS_INLINE void lrslr(const Image& im, Symmetry sym, Keep& keep) {
  const CentreLink& b = im.left_right;
  if (!b.crossing) return;
  const double t = wrap(b.angle + kHalfPi + b.tangent_turn);
  keep({BaseWord::lrslr, sym, {t, -kHalfPi, 4.0 - b.tangent, -kHalfPi, wrap(t - im.phi)}});
}

/// Every formula, for an image of the goal under time flip and/or reflection.
template <class Keep>
QUADSTEER_RS_INLINE void solve_image(const Image& im, Symmetry sym, Keep& keep) {
  lsl(im, sym, keep);
  lsr(im, sym, keep);
  lrl(im, sym, keep);
  lrlr_cusp_between_equal_arcs(im, sym, keep);
  lrlr_cusps_around_equal_arcs(im, sym, keep);
  lrsl(im, sym, keep);
  lrsr(im, sym, keep);
  lrslr(im, sym, keep);
}

/// Only the formulas whose reversed words are new: CC|C from C|CC and CSC(π/2)|C from C|C(π/2)SC. LSL, LSR,
/// CCCC and CCSCC read backwards are their own reflections, already covered by solve_image.
template <class Keep>
QUADSTEER_RS_INLINE void solve_backwards_image(const Image& im, Symmetry sym, Keep& keep) {
  lrl(im, sym, keep);
  lrsl(im, sym, keep);
  lrsr(im, sym, keep);
}

constexpr Symmetry kIdentity{}, kFlip{true, false, false}, kReflect{false, true, false};
constexpr Symmetry kFlipReflect{true, true, false}, kBack{false, false, true}, kBackFlip{true, false, true};
constexpr Symmetry kBackReflect{false, true, true}, kBackFlipReflect{true, true, true};

/// Keeps the shortest candidate; ties keep the first.
class KeepShortest {
 public:
  void operator()(const Candidate& c) {
    const double total = total_length(c.lengths);
    if (total < best_total_) {
      best_total_ = total;
      best_ = c;
    }
  }
  double total() const { return best_total_; }
  const Candidate& best() const { return best_; }

 private:
  double best_total_ = std::numeric_limits<double>::infinity();
  Candidate best_;
};

/// distance(): the same minimum as KeepShortest, without a branch per candidate.
class KeepShortestLength {
 public:
  void operator()(const Candidate& c) { best_total_ = std::min(best_total_, total_length(c.lengths)); }
  double total() const { return best_total_; }

 private:
  double best_total_ = std::numeric_limits<double>::infinity();
};

/// The price of a candidate under `p` (lengths in radius units, so `radius` converts them to metres). Negligible
/// segments are skipped, as without_negligible_segments() drops them, so they add no junction.
double price(const Candidate& c, const Pricing& p, double radius) {
  const WordShape& shape = kShapes[static_cast<int>(c.word)];
  double cost = 0.0;
  bool has_before = p.has_previous;
  double steer_before = p.previous_steer;
  bool reverse_before = p.previous_direction < 0;
  for (int i = 0; i < shape.count; ++i) {
    const int from = c.symmetry.backwards ? shape.count - 1 - i : i;
    const double length = c.symmetry.time_flip ? -c.lengths[from] : c.lengths[from];
    const double magnitude = std::fabs(length);
    if (magnitude <= kNegligible) continue;
    const Steer steer = shape.steer[from];
    double unit = steer == Steer::left ? 1.0 : steer == Steer::right ? -1.0 : 0.0;
    if (c.symmetry.reflect) unit = -unit;
    const bool reverse = std::signbit(length);
    const double rate = unit == 0.0 ? (reverse ? p.straight_reverse : p.straight_forward)
                                    : (reverse ? p.arc_reverse : p.arc_forward);
    cost += magnitude * radius * rate;
    if (has_before) {
      cost += p.steer_change * std::fabs(unit - steer_before);
      if (reverse != reverse_before) cost += p.direction_change;
    }
    has_before = true;
    steer_before = unit;
    reverse_before = reverse;
  }
  return cost;
}

/// The least rate per metre of a pricing: no path of total length ℓ costs less than ℓ times it.
double least_rate(const Pricing& p) {
  return std::max(0.0, std::min({p.straight_forward, p.straight_reverse, p.arc_forward, p.arc_reverse}));
}

/// Keeps the `capacity` cheapest candidates, cheapest first. Two formulas can give the same path (one word
/// reached through two symmetries, or a degenerate segment): a candidate that matches a kept one in price and
/// length is the same path and is dropped. Ties keep the first.
class KeepCheapest {
 public:
  KeepCheapest(const Pricing& pricing, double radius, int capacity)
      : pricing_(pricing), radius_(radius), least_rate_(least_rate(pricing) * radius), capacity_(capacity) {}

  void operator()(const Candidate& c) {
    const double length = total_length(c.lengths);
    if (count_ == capacity_ && !(length * least_rate_ < kept_[count_ - 1].cost)) return;  // cannot be cheaper
    const double cost = price(c, pricing_, radius_);
    if (count_ == capacity_ && !(cost < kept_[count_ - 1].cost)) return;
    for (int i = 0; i < count_; ++i)
      if (std::fabs(kept_[i].cost - cost) <= 1e-9 * (1.0 + cost) && std::fabs(kept_[i].length - length) <= 1e-9)
        return;
    int at = count_ < capacity_ ? count_++ : count_ - 1;
    for (; at > 0 && cost < kept_[at - 1].cost; --at) kept_[at] = kept_[at - 1];
    kept_[at] = {cost, length, c};
  }
  int count() const { return count_; }
  double cost(int i) const { return kept_[i].cost; }
  const Candidate& candidate(int i) const { return kept_[i].candidate; }

 private:
  struct Kept {
    double cost, length;
    Candidate candidate;
  };
  const Pricing& pricing_;
  double radius_;
  double least_rate_;  // per unit of length in radius units
  int capacity_;
  int count_ = 0;
  std::array<Kept, kMaxCheapest> kept_{};
};

/// cheapest_cost(): the least price only.
class KeepLowestPrice {
 public:
  KeepLowestPrice(const Pricing& pricing, double radius)
      : pricing_(pricing), radius_(radius), least_rate_(least_rate(pricing) * radius) {}
  void operator()(const Candidate& c) {
    if (total_length(c.lengths) * least_rate_ < best_) best_ = std::min(best_, price(c, pricing_, radius_));
  }
  double cost() const { return best_; }

 private:
  const Pricing& pricing_;
  double radius_;
  double least_rate_;
  double best_ = std::numeric_limits<double>::infinity();
};

/// The search behind shortest() and distance(): the two direct images cost four square roots, four direction
/// angles and up to four tangent turns; the other six images come from the identities above.
template <class Keep>
QUADSTEER_RS_INLINE void search(const Goal& g, Keep& keep) {
  const Image id = direct_image(g);
  const Image rf = direct_image(reflected(g));
  const Image tf = time_flipped(id);
  const Image tf_rf = time_flipped(rf);
  solve_image(id, kIdentity, keep);
  solve_image(tf, kFlip, keep);
  solve_image(rf, kReflect, keep);
  solve_image(tf_rf, kFlipReflect, keep);
  solve_backwards_image(backwards_image(id, rf), kBack, keep);
  solve_backwards_image(backwards_image(tf, tf_rf), kBackFlip, keep);
  solve_backwards_image(backwards_image(rf, id), kBackReflect, keep);
  solve_backwards_image(backwards_image(tf_rf, tf), kBackFlipReflect, keep);
}

Goal goal_in_start_frame(const Pose& from, const Pose& to, double radius) {
  const Pose local = to_local(from, to);
  return {local.x / radius, local.y / radius, local.theta, portable::sin(local.theta), portable::cos(local.theta)};
}

Steer mirrored(Steer s) { return s == Steer::left ? Steer::right : s == Steer::right ? Steer::left : s; }

/// The candidate's path for the original goal, lengths still in radius units.
Path unscaled_path(const Candidate& c) {
  const WordShape& shape = kShapes[static_cast<int>(c.word)];
  Path p;
  p.count = shape.count;
  for (int i = 0; i < shape.count; ++i) {
    const int from = c.symmetry.backwards ? shape.count - 1 - i : i;
    const Steer steer = shape.steer[from];
    const double length = c.lengths[from];
    p.segments[i] = {c.symmetry.reflect ? mirrored(steer) : steer, c.symmetry.time_flip ? -length : length};
  }
  p.length = total_length(c.lengths);
  return p;
}

/// Drops negligible segments and merges neighbours with the same steer and direction (both exact: an arc split
/// in two is the same arc).
Path without_negligible_segments(const Path& p) {
  Path out;
  out.length = p.length;
  for (int i = 0; i < p.count; ++i) {
    const Segment& seg = p.segments[i];
    if (std::fabs(seg.length) <= kNegligible) continue;
    if (out.count > 0) {
      Segment& last = out.segments[out.count - 1];
      if (last.steer == seg.steer && std::signbit(last.length) == std::signbit(seg.length)) {
        last.length += seg.length;
        continue;
      }
    }
    out.segments[out.count++] = seg;
  }
  return out;
}

Path scaled(Path p, double radius) {
  for (int i = 0; i < p.count; ++i) p.segments[i].length *= radius;
  p.length *= radius;
  return p;
}

/// all_candidates(): moves a length onto its word's side when it is off by rounding; false if it is not.
/// An arc just past −π on the wrong side is the same arc as one just short of +π (a full turn apart).
bool fit_sign(double& length, int sign, bool is_arc) {
  if (sign == 0) return true;
  const double signed_length = sign * length;
  if (signed_length >= 0.0) return true;
  if (signed_length >= -kSignSlack) {
    length = sign > 0 ? 0.0 : -0.0;
    return true;
  }
  if (is_arc && signed_length <= -kPi + kSignSlack) {
    length += sign * kTwoPi;
    return true;
  }
  return false;
}

/// Collects the candidates that satisfy their word's sign pattern, one per word.
class KeepEveryWord {
 public:
  explicit KeepEveryWord(double radius) : radius_(radius) {}

  void operator()(Candidate c) {
    const WordShape& shape = kShapes[static_cast<int>(c.word)];
    for (int i = 0; i < shape.count; ++i)
      if (!fit_sign(c.lengths[i], shape.sign[i], shape.steer[i] != Steer::straight)) return;
    const Path path = scaled(unscaled_path(c), radius_);
    const std::string word = path.word();
    for (Path& kept : paths_) {
      if (kept.word() != word) continue;
      if (path.length < kept.length) kept = path;
      return;
    }
    paths_.push_back(path);
  }
  std::vector<Path> take() { return std::move(paths_); }

 private:
  double radius_;
  std::vector<Path> paths_;
};

/// The end of one segment in closed form: along the chord 2R·sin(l/2R) at the mean heading θ + κl/2
/// (the straight line being the limit κ → 0), which stays accurate for very short arcs.
Pose advance(const Pose& p, Steer steer, double length, double radius) {
  const double kappa = curvature(steer, radius);
  const double turn = kappa * length;
  const double chord = steer == Steer::straight ? length : 2.0 * radius * portable::sin(0.5 * length / radius);
  const double mean_heading = p.theta + 0.5 * turn;
  return {p.x + chord * portable::cos(mean_heading), p.y + chord * portable::sin(mean_heading),
          normalize_angle(p.theta + turn)};
}

int direction_of(const Segment& seg) { return std::signbit(seg.length) ? -1 : +1; }

#undef QUADSTEER_RS_INLINE

}  // namespace

std::string Path::word() const {
  std::string w;
  for (int i = 0; i < count; ++i) {
    const Steer steer = segments[i].steer;
    w += steer == Steer::left ? 'L' : steer == Steer::right ? 'R' : 'S';
    w += std::signbit(segments[i].length) ? '-' : '+';
  }
  return w;
}

ReedsShepp::ReedsShepp(double turning_radius) : radius_(turning_radius) {
  if (!(turning_radius > 0.0) || !std::isfinite(turning_radius))
    throw std::invalid_argument("ReedsShepp: turning radius must be > 0 and finite");
}

Path ReedsShepp::shortest(const Pose& from, const Pose& to) const {
  KeepShortest keep;
  search(goal_in_start_frame(from, to, radius_), keep);
  return scaled(without_negligible_segments(unscaled_path(keep.best())), radius_);
}

double ReedsShepp::distance(const Pose& from, const Pose& to) const {
  KeepShortestLength keep;
  search(goal_in_start_frame(from, to, radius_), keep);
  return keep.total() * radius_;
}

int ReedsShepp::cheapest(const Pose& from, const Pose& to, const Pricing& pricing, PricedPath* out,
                         int count) const {
  KeepCheapest keep(pricing, radius_, std::clamp(count, 1, kMaxCheapest));
  search(goal_in_start_frame(from, to, radius_), keep);
  for (int i = 0; i < keep.count(); ++i)
    out[i] = {scaled(without_negligible_segments(unscaled_path(keep.candidate(i))), radius_), keep.cost(i)};
  return keep.count();
}

double ReedsShepp::cheapest_cost(const Pose& from, const Pose& to, const Pricing& pricing) const {
  KeepLowestPrice keep(pricing, radius_);
  search(goal_in_start_frame(from, to, radius_), keep);
  return keep.cost();
}

std::vector<Path> ReedsShepp::all_candidates(const Pose& from, const Pose& to) const {
  const Goal g = goal_in_start_frame(from, to, radius_);
  KeepEveryWord keep(radius_);
  for (const bool back : {false, true}) {
    for (const Symmetry base : {kIdentity, kFlip, kReflect, kFlipReflect}) {
      Goal image = g;
      if (base.time_flip) image = time_flipped(image);
      if (base.reflect) image = reflected(image);
      const Symmetry sym{base.time_flip, base.reflect, back};
      if (back)
        solve_backwards_image(direct_image(backwards(image)), sym, keep);
      else
        solve_image(direct_image(image), sym, keep);
    }
  }
  return keep.take();
}

Pose interpolate(const Pose& from, const Path& path, double radius, double s) {
  Pose pose = from;
  double remaining = s;
  for (int i = 0; i < path.count && remaining > 0.0; ++i) {
    const Segment& seg = path.segments[i];
    const double travelled = std::min(remaining, std::fabs(seg.length));
    pose = advance(pose, seg.steer, direction_of(seg) * travelled, radius);
    remaining -= travelled;
  }
  return pose;
}

std::vector<Sample> sample(const Pose& from, const Path& path, double radius, double step) {
  const bool use_grid = step > 0.0 && std::isfinite(step);
  std::vector<Sample> out;
  if (use_grid) out.reserve(static_cast<std::size_t>(path.length / step) + path.count + 2);
  if (path.count == 0) {
    out.push_back({from, +1, 0.0, 0.0});
    return out;
  }
  const double merge = use_grid ? 1e-9 * step : 0.0;
  Pose start = from;  // of the current segment
  double s_start = 0.0;
  for (int i = 0; i < path.count; ++i) {
    const Segment& seg = path.segments[i];
    const int dir = direction_of(seg);
    const double kappa = curvature(seg.steer, radius);
    if (i == 0) out.push_back({start, dir, kappa, 0.0});
    const double s_end = s_start + std::fabs(seg.length);
    if (use_grid) {
      // Grid points are counted from the path's start, each integrated from its segment's start.
      for (double k = std::floor(s_start / step) + 1.0; k * step < s_end - merge; k += 1.0) {
        const double s = k * step;
        if (s <= s_start + merge) continue;
        out.push_back({advance(start, seg.steer, dir * (s - s_start), radius), dir, kappa, s});
      }
    }
    const Pose end = advance(start, seg.steer, seg.length, radius);
    const bool last = i + 1 == path.count;
    const Segment& leaving = last ? seg : path.segments[i + 1];
    out.push_back({end, direction_of(leaving), curvature(leaving.steer, radius), s_end});
    start = end;
    s_start = s_end;
  }
  return out;
}

}  // namespace quadsteer::rs
