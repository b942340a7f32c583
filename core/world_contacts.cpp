// The contact_forces phase: one pass over the candidate pairs. For each
// pair: gather the two bodies, test the overlap, build the kinematic input,
// evaluate the law, scatter force and moment to the bodies (a clump pebble
// scatters to its clump). The law, the plain-disc specialisation and the
// optional energy / recording work are template parameters, chosen once per
// step outside the loop.
#include "core/kinematics.h"
#include "core/threads.h"
#include "core/world.h"

#include <algorithm>
#include <cmath>

namespace sb {

namespace {

// Prefetch. The pairs are sorted by their first disc and the discs laid
// out along a Morton curve, so the first disc's data stream through the
// caches in order, but the second's are a jump ahead (the index gap |i - j|
// of touching discs: median 4, 90th percentile 75, 5% above 256; README.md
// "Cost against size"), and each of its eight arrays (position, velocity,
// spin, radius, material, inverse mass, force, moment) is a cache miss
// once the bodies outgrow the caches. From kPrefetchFromBodies discs the
// plain-disc pass asks for the second disc's lines kPrefetchPairs pairs
// ahead. Measured on the benchmark (one thread, plain law, README.md
// "Cost against size"): at 10^6 discs the contact pass takes 34.5-35 ns per
// disc and step against 44 without, at 10^5 2% less than without, and at
// 10^4, where the bodies fit in the caches, 6% more (the prefetches' own
// cost): hence the threshold. 16, 24 and 40 pairs ahead did the same;
// the first disc's lines 64-512 bodies ahead, or only the second's four
// 16-byte arrays, did less.
constexpr std::size_t kPrefetchFromBodies = 100000;
constexpr std::size_t kPrefetchPairs = 24;

}  // namespace

bool World::prefetch_pays() const {
  return prefetch_from_ >= 0 ? bodies_.pos.size() >= static_cast<std::size_t>(prefetch_from_)
                             : bodies_.pos.size() >= kPrefetchFromBodies;
}

// Threads for a loop of `items` iterations (core/threads.h).
int World::threads_for(std::size_t items) const { return sb::threads_for(items, settings_.threads); }

std::pair<std::size_t, std::size_t> World::body_range(std::size_t t, std::size_t t_count) const {
  const std::size_t n = bodies_.pos.size();
  if (chunks_.size() == t_count && static_cast<std::size_t>(chunks_.back().own_hi) == n)
    return {static_cast<std::size_t>(chunks_[t].own_lo), static_cast<std::size_t>(chunks_[t].own_hi)};
  return {n * t / t_count, n * (t + 1) / t_count};
}

// The particle pairs in one chunk, or in one chunk per thread, then the
// wall pairs. The pass starts the bodies' force and moment sums from zero.
//
// Threaded, thread t owns the bodies [R_t, R_t+1): it zeroes their sums
// and adds to them directly; a load on a body outside its range goes to
// its spill list. R_t is the body of the first pair of thread t's chunk:
// the pairs are sorted by their first shape (compact_pairs) and the shapes
// by place (a sample's discs are laid out along a Morton curve), so most
// pairs have both bodies in their thread's range and few spill (any
// partition is correct; this one only makes spills rare). After a barrier
// each thread adds the spills on its own bodies (every thread's list, in
// thread order), then computes the wall contacts of its own bodies (in
// pair order) into its own sums of the walls' loads, added after the pass
// in thread order. A body's loads are summed in its owner's pair order,
// then the spills on it in thread order, then its wall pairs in pair
// order (on one thread: its particle pairs, then its wall pairs). A run
// is repeatable for a given thread count; between counts the sums differ
// in round-off, and the records come in another order.
//
// Why the owners, not the calling thread, add the spills and the wall
// contacts: the integration that follows runs each body on its owner
// (body_range), and a body whose force line another core wrote last is
// fetched from that core's cache. With the wall contacts and the spills on
// the calling thread (~500 of the benchmark's 10^4 bodies per step), the
// second thread integrated its half 1.6 times slower than the first (9.8
// against 6.0 ns per body, README.md "Threads").
//
// Nothing is allocated after the first threaded steps: the per-thread
// lists keep their storage. (The pass used to sum into a full force and
// moment buffer per thread, zeroed every step and reduced after: three
// more sweeps over every body, which ate the second thread's gain.)
template <class F, class G>
void World::contact_pass(F&& chunk_of, G&& walls_of, const StepContext& ctx) {
  const std::size_t np = pp_.size();
  const int nt = threads_for(np);
  const bool record = ctx.record, work = ctx.track_work;
  const std::size_t nb = bodies_.pos.size(), nw = walls_.force.size();
  const bool prefetch = plain_ && prefetch_pays();
  auto finish = [this, work](const ContactChunk& c) {
    if (work) {
      work_.add_contacts(c.work);
      work_.add_contacts(c.wall_work);
    }
    if (c.bad) fail_overlap(c.bad_a, c.bad_b, c.bad_overlap, c.bad_radius);
  };
  if (nt <= 1) {
    std::fill(bodies_.force.begin(), bodies_.force.end(), Vec2(0.0, 0.0));
    std::fill(bodies_.moment.begin(), bodies_.moment.end(), 0.0);
    ContactChunk c;
    c.k0 = 0;
    c.k1 = np;
    c.own_lo = 0;
    c.own_hi = static_cast<Index>(nb);
    c.force = bodies_.force.data();
    c.moment = bodies_.moment.data();
    c.wall_force = walls_.force.data();
    c.wall_stiffness = walls_.stiffness.data();
    c.records = record ? &records_ : nullptr;
    c.dissipation = ctx.dissipation ? &dissipation_ : nullptr;
    c.rows = ctx.implicit ? &rows_ : nullptr;
    c.want_elastic = ctx.elastic_now;
    c.prefetch = prefetch;
    chunk_of(c);
    walls_of(c);
    finish(c);
    return;
  }
  const auto t_count = static_cast<std::size_t>(nt);
  thread_spill_.resize(t_count);
  thread_records_.resize(t_count);
  thread_dissipation_.resize(t_count);
  thread_rows_.resize(t_count);
  thread_wall_force_.resize(t_count);
  thread_wall_stiffness_.resize(t_count);
  chunks_.assign(t_count, ContactChunk{});
  Index lo = 0;
  for (std::size_t t = 0; t < t_count; ++t) {
    ContactChunk& c = chunks_[t];
    c.k0 = np * t / t_count;
    c.k1 = np * (t + 1) / t_count;
    c.own_lo = lo;
    if (t + 1 < t_count) {
      const Index first = pp_[c.k1].a;  // the next chunk's first pair
      lo = std::clamp(plain_ ? first : shapes_.body[static_cast<std::size_t>(first)], lo, static_cast<Index>(nb));
    } else {
      lo = static_cast<Index>(nb);
    }
    c.own_hi = lo;
  }
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = thread_index();
    ContactChunk& c = chunks_[t];
    std::fill(bodies_.force.begin() + c.own_lo, bodies_.force.begin() + c.own_hi, Vec2(0.0, 0.0));
    std::fill(bodies_.moment.begin() + c.own_lo, bodies_.moment.begin() + c.own_hi, 0.0);
    // Room for the most a chunk can spill, two loads a pair, so that the
    // loop never checks: a list grown in the loop (push_back) made the
    // threaded pass 18% slower (README.md "Threads"), for ~170 bytes per
    // disc saved at 10^5.
    std::vector<SpilledLoad>& spill = thread_spill_[t];
    if (spill.size() < 2 * (c.k1 - c.k0) + 1) spill.resize(2 * (c.k1 - c.k0) + 1);
    thread_records_[t].clear();
    thread_dissipation_[t].clear();
    thread_rows_[t].clear();
    thread_wall_force_[t].assign(nw, Vec2(0.0, 0.0));
    thread_wall_stiffness_[t].assign(nw, 0.0);
    c.force = bodies_.force.data();
    c.moment = bodies_.moment.data();
    c.spill = spill.data();
    c.wall_force = thread_wall_force_[t].data();
    c.wall_stiffness = thread_wall_stiffness_[t].data();
    c.records = record ? &thread_records_[t] : nullptr;
    c.dissipation = ctx.dissipation ? &thread_dissipation_[t] : nullptr;
    c.rows = ctx.implicit ? &thread_rows_[t] : nullptr;
    c.want_elastic = ctx.elastic_now;
    c.prefetch = prefetch;
    chunk_of(c);
#pragma omp barrier
    const auto own_span = static_cast<std::size_t>(c.own_hi - c.own_lo);
    for (const ContactChunk& from : chunks_)
      for (std::size_t i = 0; i < from.spilled; ++i) {
        const SpilledLoad& l = from.spill[i];
        if (static_cast<std::size_t>(l.body - c.own_lo) >= own_span) continue;
        bodies_.force[static_cast<std::size_t>(l.body)] += l.force;
        bodies_.moment[static_cast<std::size_t>(l.body)] += l.moment;
      }
    walls_of(c);
  }
  for (std::size_t t = 0; t < t_count; ++t) {
    const ContactChunk& c = chunks_[t];
    for (std::size_t w = 0; w < nw; ++w) {
      walls_.force[w] += c.wall_force[w];
      walls_.stiffness[w] += c.wall_stiffness[w];
    }
    // A row's record index was into its thread's records.
    const auto record_offset = static_cast<std::int64_t>(records_.size());
    for (DashpotRow& row : thread_rows_[t]) {
      if (row.record >= 0) row.record += record_offset;
      rows_.push_back(row);
    }
    if (record) records_.insert(records_.end(), thread_records_[t].begin(), thread_records_[t].end());
    if (ctx.dissipation)
      dissipation_.insert(dissipation_.end(), thread_dissipation_[t].begin(), thread_dissipation_[t].end());
    finish(c);
  }
}

void World::contact_forces(const StepContext& ctx) {
  // The bodies' sums start in contact_pass (each thread zeroes its own).
  std::fill(walls_.force.begin(), walls_.force.end(), Vec2(0.0, 0.0));
  std::fill(walls_.stiffness.begin(), walls_.stiffness.end(), 0.0);
  if (ctx.record) {
    records_.clear();
    recorded_step_ = step_;
  }
  dissipation_.clear();
  rows_.clear();
  std::visit(
      [&](const auto& table) {
        using Law = typename std::decay_t<decltype(table)>::LawType;
        auto& h = std::get<Histories<Law>>(hist_);
        // 24 instantiations of the loop (energy, records, threaded split,
        // and plain discs, plain discs with the look-ahead, or clumps: a
        // look-ahead tested at run time cost the 10^4-disc benchmark's
        // contact pass 6% with no prefetch made), 48 for a law with a
        // moment dashpot (with and without the implicit phase's rows: a
        // loop that may push a row calls out of it, and keeps fewer values
        // in registers for that even where it never does: 5% of the
        // rolling-friction benchmark's step); one is picked per step.
        auto run = [&]<bool kWork, bool kRecord>() {
          auto chunk_of = [&](ContactChunk& c) {
            auto pass = [&]<bool kRows>() {
              auto split = [&]<bool kSplit>() {
                if (plain_ && c.prefetch)
                  particle_contacts<Law, true, kWork, kRecord, kRows, kSplit, true>(table, h.pp, c);
                else if (plain_)
                  particle_contacts<Law, true, kWork, kRecord, kRows, kSplit, false>(table, h.pp, c);
                else
                  particle_contacts<Law, false, kWork, kRecord, kRows, kSplit, false>(table, h.pp, c);
              };
              if (c.spill)
                split.template operator()<true>();
              else
                split.template operator()<false>();
            };
            if constexpr (Law::kHasMomentDashpot) {
              if (c.rows)
                pass.template operator()<true>();
              else
                pass.template operator()<false>();
            } else {
              pass.template operator()<false>();
            }
          };
          auto walls_of = [&](ContactChunk& c) { wall_contacts<Law, kWork, kRecord>(table, h.pw, c); };
          contact_pass(chunk_of, walls_of, ctx);
        };
        if (ctx.track_work) {
          if (ctx.record)
            run.template operator()<true, true>();
          else
            run.template operator()<true, false>();
        } else {
          if (ctx.record)
            run.template operator()<false, true>();
          else
            run.template operator()<false, false>();
        }
      },
      law_);
}

template <class Law, bool kPlain, bool kWork, bool kRecord, bool kRows, bool kSplit, bool kPrefetch>
void World::particle_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist,
                              ContactChunk& chunk) const {
  using History = typename Law::History;
  const std::size_t k_begin = chunk.k0, k_end = chunk.k1;
  const Pair* pairs = pp_.data();
  History* hs = hist.data();
  const Vec2* spos = kPlain ? bodies_.pos.data() : shapes_.world_pos.data();  // shape centres
  const Vec2* bpos = bodies_.pos.data();
  const double* rad = shapes_.radius.data();
  const Index* body = shapes_.body.data();
  const std::uint16_t* mat = shapes_.material.data();
  const Vec2* vel = bodies_.vel.data();
  const double* om = bodies_.omega.data();
  const double* inv_m = bodies_.inv_mass.data();
  const double* inv_i = bodies_.inv_inertia.data();
  Vec2* force = chunk.force;
  double* moment = chunk.moment;
  const auto* params = table.params.data();
  const int nm = table.n_materials;
  const double dt = dt_;
  const double ov_ratio = settings_.max_overlap_ratio;
  ContactWork work;
  (void)inv_i;
  (void)bpos;
  (void)body;

  // Pairs are sorted by a (World::compact_pairs), so runs of pairs share
  // body A: its force and moment are summed in registers and written once
  // per run instead of a read-modify-write per pair.
  Index acc_body = -1;
  Vec2 acc_f(0.0, 0.0);
  double acc_m = 0.0;
  // A load on a body: added, or (threaded, a body another thread owns)
  // spilled. The unsigned compare tests own_lo <= body < own_hi at once.
  [[maybe_unused]] const auto own_lo = chunk.own_lo;
  [[maybe_unused]] const auto own_span = static_cast<std::size_t>(chunk.own_hi - chunk.own_lo);
  [[maybe_unused]] SpilledLoad* spill = chunk.spill;
  [[maybe_unused]] std::size_t spilled = 0;
  auto add = [&](Index to, const Vec2& f, double m) {
    if constexpr (kSplit) {
      if (static_cast<std::size_t>(to - own_lo) >= own_span) [[unlikely]] {
        spill[spilled++] = {to, m, f};
        return;
      }
    }
    force[to] += f;
    moment[to] += m;
  };
  auto flush = [&]() {
    if (acc_body >= 0) add(acc_body, acc_f, acc_m);
  };

  // The pairs whose second disc is prefetched: [k_begin, prefetch_end).
  static_assert(kPlain || !kPrefetch, "the look-ahead is the plain discs' (body = shape)");
  [[maybe_unused]] const std::size_t prefetch_end = k_end - k_begin > kPrefetchPairs ? k_end - kPrefetchPairs : k_begin;
  for (std::size_t k = k_begin; k < k_end; ++k) {
    const Index a = pairs[k].a, b = pairs[k].b;
    if (kPrefetch && k < prefetch_end) {
      const auto q = static_cast<std::size_t>(pairs[k + kPrefetchPairs].b);
      __builtin_prefetch(&spos[q]);
      __builtin_prefetch(&vel[q]);
      __builtin_prefetch(&om[q]);
      __builtin_prefetch(&rad[q]);
      __builtin_prefetch(&inv_m[q]);
      __builtin_prefetch(&mat[q]);
      __builtin_prefetch(&force[q], 1);
      __builtin_prefetch(&moment[q], 1);
    }
    const Vec2 d = spos[b] - spos[a];
    const double ra = rad[a], rb = rad[b], rs = ra + rb;
    const double d2 = d.squaredNorm();
    if (separated(d2, rs)) {
      hs[k] = History{};  // separated: the contact's history ends
      continue;
    }
    // core/contact_geometry.h, piece by piece (disc_pair() is the same in
    // one call): n, t, overlap, and rho_a, rho_b, the distances from the
    // disc centres to the contact point.
    const double dist = std::sqrt(d2);
    // A law with a rolling velocity (003's rolling friction) takes 1/d^2
    // here: the rate of turn of the centres' line is (v_B - v_A).perp(d) /
    // d^2, the rolling friction's force pair acts along perp(d) / d^2, and
    // n = d dist / d^2. One division where there were two, and it starts
    // beside the square root instead of after it: 9% of the
    // rolling-friction benchmark's step (README.md, "Running cases").
    [[maybe_unused]] double inv_d2 = 0.0;  // 1/m^2
    if constexpr (Law::kNeedsRollingVelocity) inv_d2 = 1.0 / d2;
    const Vec2 n = Law::kNeedsRollingVelocity ? pair_normal(d, dist, inv_d2) : pair_normal(d, dist);
    const Vec2 t = perp(n);
    const double ov = contact_overlap(rs, dist);
    const double rha = contact_rho(ra, ov), rhb = contact_rho(rb, ov);
    if (ov > ov_ratio * std::min(ra, rb)) [[unlikely]] {
      chunk.fail(a, b, ov, std::min(ra, rb));  // thrown after the pass
    }
    const Index ba = kPlain ? a : body[a], bb = kPlain ? b : body[b];

    ContactInput in;
    in.overlap = ov;
    in.dt = dt;
    // Kinematics (core/kinematics.h): vn = v_c.n, vs = v_c.t with v_c the
    // velocity of B's material point at the contact relative to A's.
    Vec2 la, lb;  // m, centroid -> contact point, for clump pebbles
    if constexpr (kPlain) {
      const Vec2 dv = vel[b] - vel[a];
      in.vn = dv.dot(n);
      in.vs = slip_rate(dv, t, om[a], rha, om[b], rhb);
    } else {
      const ContactMotion cm =
          contact_motion(contact_point(spos[a], rha, n), bpos[ba], vel[ba], om[ba], bpos[bb], vel[bb], om[bb]);
      la = cm.la;
      lb = cm.lb;
      in.vn = cm.vc.dot(n);
      in.vs = cm.vc.dot(t);
    }
    in.w_rel = om[bb] - om[ba];
    in.inv_m_sum = inv_m[ba] + inv_m[bb];
    in.implicit_moment_dashpot = kRows;
    if constexpr (Law::RollingPart::kActive) {
      in.inv_i_sum = inv_i[ba] + inv_i[bb];
      in.r_min = std::min(ra, rb);
    }
    if constexpr (Law::RollingPart::kNeedsEffectiveRadius) in.r_eff = ra * rb / rs;
    if constexpr (Law::kNeedsRollingVelocity) {
      // kinematics.h: v_r = (u_A + u_B)/2, u_A = rho_A (Omega - w_A),
      // u_B = -rho_B (Omega - w_B), Omega the rate of turn of the line of
      // the disc centres.
      Vec2 dv = vel[bb] - vel[ba];
      if constexpr (!kPlain) dv += cross(om[bb], Vec2(spos[b] - bpos[bb])) - cross(om[ba], Vec2(spos[a] - bpos[ba]));
      in.vr = rolling_velocity(dv.dot(perp(d)) * inv_d2, om[ba], rha, om[bb], rhb);
    }
    const auto& p = params[mat[a] * nm + mat[b]];
    ContactWork cw;
    cw.want_elastic = chunk.want_elastic;
    const ContactOutput o = Law::template eval<kWork>(p, hs[k], in, &cw);
    const Vec2 f = o.fn * n + o.ft * t;  // on B
    if (ba != acc_body) {
      flush();
      acc_body = ba;
      acc_f.setZero();
      acc_m = 0.0;
    }
    // Force on B's centre and the moments on A and B, scattered once.
    Vec2 fb = f;
    double ma, mb;  // N m
    if constexpr (kPlain) {
      // l_A = rha*n, l_B = -rhb*n; l x (ft*t) = (l.n)*ft since n x t = 1.
      ma = -(rha * o.ft + o.m);
      mb = -rhb * o.ft + o.m;
    } else {
      ma = cross(la, -f) - o.m;
      mb = cross(lb, f) + o.m;
    }
    if constexpr (Law::kNeedsRollingVelocity) {
      // The rolling friction force as the generalised force of v_r
      // (rolling_laws.h): torques -/+ rho f_r / 2, and for unequal radii a
      // force pair at the disc centres.
      const double half_fr = 0.5 * o.fr;  // N
      const Vec2 fc = ((rha - rhb) * inv_d2 * half_fr) * perp(d);  // on B's centre
      fb += fc;
      ma -= rha * half_fr;
      mb += rhb * half_fr;
      if constexpr (!kPlain) {
        ma += cross(Vec2(spos[a] - bpos[ba]), Vec2(-fc));
        mb += cross(Vec2(spos[b] - bpos[bb]), fc);
      }
    }
    acc_f -= fb;
    acc_m += ma;
    add(bb, fb, mb);
    if constexpr (kRecord) {
      chunk.records->push_back({a, b, contact_point(spos[a], rha, n), n, ov, o.fn, o.ft, o.m, o.sliding, bpos[bb] - bpos[ba]});
    }
    if constexpr (kRows) {
      // The moment dashpot, left to implicit_dashpots (its moment is added
      // to the bodies and the record there).
      if (const double c_dash = Law::RollingPart::moment_dashpot(p.rolling); c_dash > 0.0) {
        const std::int64_t record = kRecord ? static_cast<std::int64_t>(chunk.records->size()) - 1 : -1;
        chunk.rows->push_back({ba, bb, c_dash, o.m, o.m_limit, in.w_rel, 0.0, record});
      }
    }
    if constexpr (kWork) {
      work.slip += cw.slip;
      work.roll += cw.roll;
      work.visc += cw.visc;
      work.elastic += cw.elastic;
      if (chunk.dissipation && (cw.slip != 0.0 || cw.roll != 0.0))
        chunk.dissipation->push_back({contact_point(spos[a], rha, n), t, cw.slip, cw.roll});
    }
  }
  flush();
  chunk.work = work;
  if constexpr (kSplit) chunk.spilled = spilled;
}

template <class Law, bool kWork, bool kRecord>
void World::wall_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist,
                          ContactChunk& chunk) {
  using History = typename Law::History;
  const std::size_t np = pw_.size();
  const auto own_lo = chunk.own_lo;
  const auto own_span = static_cast<std::size_t>(chunk.own_hi - chunk.own_lo);
  const bool implicit = chunk.rows != nullptr;
  ContactWork work;
  for (std::size_t k = 0; k < np; ++k) {
    const auto w = static_cast<std::size_t>(pw_[k].a);
    const auto s = static_cast<std::size_t>(pw_[k].b);
    const Index body = shapes_.body[s];
    if (static_cast<std::size_t>(body - own_lo) >= own_span) continue;  // another thread's body
    const Vec2& c = shapes_.world_pos[s];
    const double r = shapes_.radius[s];
    const Vec2 q = closest_point_on_segment(walls_.p0[w], walls_.p1[w], c);
    const Vec2 d = c - q;
    const double d2 = d.squaredNorm();
    if (separated(d2, r)) {
      hist[k] = History{};
      continue;
    }
    // core/contact_geometry.h, piece by piece (disc_wall() is the same in
    // one call): n from the wall (A) to the disc (B), the contact point in
    // the middle of the overlap.
    const double dist = std::sqrt(d2);
    const Vec2 n = wall_normal(d, dist);
    const Vec2 t = perp(n);
    const double ov = contact_overlap(r, dist);
    const double rho = contact_rho(r, ov);
    const Vec2 cp = contact_point_wall(c, rho, n);
    if (ov > settings_.max_overlap_ratio * r) [[unlikely]] {
      chunk.fail(-static_cast<Index>(w) - 1, static_cast<Index>(s), ov, r);  // thrown after the pass
    }
    const auto b = static_cast<std::size_t>(body);
    // Lever arm from B's centroid, velocity of B's material point relative
    // to the wall (kinematics.h).
    const WallContactMotion cm = wall_contact_motion(cp, walls_.vel[w], bodies_.pos[b], bodies_.vel[b], bodies_.omega[b]);
    const Vec2 lb = cm.lb, vc = cm.vc;
    ContactInput in;
    in.overlap = ov;
    in.dt = dt_;
    in.vn = vc.dot(n);
    in.vs = vc.dot(t);
    in.w_rel = bodies_.omega[b];  // a wall does not rotate
    in.inv_m_sum = bodies_.inv_mass[b];  // a wall is infinitely heavy
    if constexpr (Law::kHasMomentDashpot) in.implicit_moment_dashpot = implicit;
    if constexpr (Law::RollingPart::kActive) {
      in.inv_i_sum = bodies_.inv_inertia[b];
      in.r_eff = r;  // 002 App. B: r_wall -> infinity
      in.r_min = r;
    }
    if constexpr (Law::kNeedsRollingVelocity) {
      // kinematics.h, wall: u_A = (v_centre - v_wall).t, u_B = rho_B w_B.
      const Vec2 vcentre = bodies_.vel[b] + cross(bodies_.omega[b], Vec2(c - bodies_.pos[b])) - walls_.vel[w];
      in.vr = rolling_velocity_wall(vcentre.dot(t), bodies_.omega[b], rho);
    }
    const auto& p = table.at(walls_.material[w], shapes_.material[s]);
    ContactWork cw;
    cw.want_elastic = chunk.want_elastic;
    const ContactOutput o = Law::template eval<kWork>(p, hist[k], in, &cw);
    const Vec2 f = o.fn * n + o.ft * t;  // on the disc
    bodies_.force[b] += f;
    bodies_.moment[b] += cross(lb, f) + o.m;
    chunk.wall_force[w] -= f;
    if constexpr (Law::kNeedsRollingVelocity) {
      // Rolling friction on a wall (rolling_laws.h): f_r / 2 on the disc's
      // centre along t (the opposite on the wall), torque rho f_r / 2.
      const Vec2 fc = (0.5 * o.fr) * t;
      bodies_.force[b] += fc;
      bodies_.moment[b] += 0.5 * rho * o.fr + cross(Vec2(c - bodies_.pos[b]), fc);
      chunk.wall_force[w] -= fc;
    }
    chunk.wall_stiffness[w] += p.normal.kn;
    if constexpr (kRecord) {
      chunk.records->push_back({-static_cast<Index>(w) - 1, static_cast<Index>(s), cp, n, ov, o.fn, o.ft, o.m, o.sliding,
                          Vec2(0.0, 0.0)});
    }
    if constexpr (Law::kHasMomentDashpot) {
      if (const double c_dash = Law::RollingPart::moment_dashpot(p.rolling); implicit && c_dash > 0.0) {
        const std::int64_t record = kRecord ? static_cast<std::int64_t>(chunk.records->size()) - 1 : -1;
        chunk.rows->push_back({-1, static_cast<Index>(b), c_dash, o.m, o.m_limit, in.w_rel, 0.0, record});
      }
    }
    if constexpr (kWork) {
      work.slip += cw.slip;
      work.roll += cw.roll;
      work.visc += cw.visc;
      work.elastic += cw.elastic;
      if (chunk.dissipation && (cw.slip != 0.0 || cw.roll != 0.0)) chunk.dissipation->push_back({cp, t, cw.slip, cw.roll});
    }
  }
  chunk.wall_work = work;
}

double World::elastic_energy() const {
  double e = 0.0;
  std::visit(
      [&](const auto& table) {
        using Law = typename std::decay_t<decltype(table)>::LawType;
        const auto& h = std::get<Histories<Law>>(hist_);
        for (std::size_t k = 0; k < pp_.size(); ++k) {
          const auto a = static_cast<std::size_t>(pp_[k].a), b = static_cast<std::size_t>(pp_[k].b);
          const double rs = shapes_.radius[a] + shapes_.radius[b];
          const DiscPairGeometry g =
              disc_pair(shapes_.world_pos[a], shapes_.radius[a], shapes_.world_pos[b], shapes_.radius[b]);
          if (g.dist >= rs) continue;
          const auto& p = table.at(shapes_.material[a], shapes_.material[b]);
          ContactInput in;
          in.overlap = g.overlap;
          in.r_eff = shapes_.radius[a] * shapes_.radius[b] / rs;
          in.r_min = std::min(shapes_.radius[a], shapes_.radius[b]);
          e += Law::energy(p, h.pp[k], p.normal.kn * in.overlap, in);
        }
        for (std::size_t k = 0; k < pw_.size(); ++k) {
          const auto w = static_cast<std::size_t>(pw_[k].a), s = static_cast<std::size_t>(pw_[k].b);
          const DiscWallGeometry g = disc_wall(walls_.p0[w], walls_.p1[w], shapes_.world_pos[s], shapes_.radius[s]);
          if (g.dist >= shapes_.radius[s]) continue;
          const auto& p = table.at(walls_.material[w], shapes_.material[s]);
          ContactInput in;
          in.overlap = g.overlap;
          in.r_eff = in.r_min = shapes_.radius[s];
          e += Law::energy(p, h.pw[k], p.normal.kn * in.overlap, in);
        }
      },
      law_);
  return e;
}

}  // namespace sb
