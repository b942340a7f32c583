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

// The threaded pass's chunks (World::contact_chunks): ~this many pairs
// each, and at most this many (body_chunk_ holds a chunk's number in 16
// bits).
constexpr std::size_t kPairsPerChunk = 2048;
constexpr std::size_t kMaxChunks = 256;

}  // namespace

bool World::prefetch_pays() const {
  return prefetch_from_ >= 0 ? bodies_.pos.size() >= static_cast<std::size_t>(prefetch_from_)
                             : bodies_.pos.size() >= kPrefetchFromBodies;
}

// Threads for a loop of `items` iterations (core/threads.h).
int World::threads_for(std::size_t items) const { return sb::threads_for(items, settings_.threads); }

const std::vector<World::BodyRange>& World::body_ranges(std::size_t t_count) {
  const std::size_t n = bodies_.pos.size();
  if (contact_threads_ == t_count && !contact_ranges_.empty() && contact_ranges_.back().hi == n) return contact_ranges_;
  even_ranges(n, t_count, split_ranges_);
  return split_ranges_;
}

void World::even_ranges(std::size_t n, std::size_t t_count, std::vector<BodyRange>& out) {
  out.resize(t_count);
  for (std::size_t t = 0; t < t_count; ++t) out[t] = {n * t / t_count, n * (t + 1) / t_count, t};
}

// The chunks of a threaded pass over `pairs` particle pairs: a number set
// by the pairs alone, not by the threads, so that every thread count from
// two on sums the same loads in the same order; a multiple of four, so
// that two or four threads of equal speed get equal shares and none takes
// over another's chunks. The 10^4-disc benchmark's 27,200 pairs make 12
// chunks of ~25 us each (its one-thread pass takes ~290 us on this
// machine): a faster thread takes over a twelfth of the pass at a time.
// More chunks spill more (every chunk's edge spills: ~850 loads a step
// there with 12).
std::size_t World::contact_chunks(std::size_t pairs) {
  return std::clamp<std::size_t>(pairs / kPairsPerChunk / 4 * 4, 2, kMaxChunks);
}

// The particle pairs in one chunk, or (threaded) in contact_chunks(np)
// chunks, then the wall pairs. The pass starts the bodies' force and
// moment sums from zero.
//
// Threaded, chunk c owns the bodies [R_c, R_c+1): whichever thread runs
// it zeroes their sums and adds to them directly; a load on a body
// outside the range goes to the chunk's spill list. R_c is the body of
// chunk c's first pair: the pairs are sorted by their first shape
// (compact_pairs) and the shapes by place (a sample's discs are laid out
// along a Morton curve), so most pairs have both bodies in their chunk's
// range and few spill (any partition is correct; this one only makes
// spills rare). The threads take the chunks from a ChunkQueue (each its
// own share first, then what is left of the others': the two vCPUs of
// this machine often run at unequal speeds, README.md "Threads"). After a
// barrier each thread adds the spills on the bodies of the chunks it ran
// (every chunk's list, in chunk order), then computes the wall contacts
// of those chunks' bodies (in pair order) into each chunk's sums of the
// walls' loads, added after the pass in chunk order, as are the chunks'
// records, rows and dissipation. A body's loads are summed in its chunk's
// pair order, then the spills on it in chunk order, then its wall pairs in
// pair order (on one thread: its particle pairs, then its wall pairs).
// None of that depends on which thread ran a chunk, nor on the number of
// threads: a run is repeatable, and the same for any thread count from
// two on; against one thread the sums differ in round-off, and the
// records come in another order.
//
// Why the thread that ran a chunk, not the calling thread, adds its spills
// and wall contacts: the integration that follows runs each body on that
// thread (body_ranges), and a body whose force line another core wrote
// last is fetched from that core's cache. With the wall contacts and the
// spills on the calling thread (~500 of the benchmark's 10^4 bodies per
// step), the second thread integrated its half 1.6 times slower than the
// first (9.8 against 6.0 ns per body, README.md "Threads").
//
// Nothing is allocated after the first threaded steps: the lists keep
// their storage. (The pass used to sum into a full force and moment
// buffer per thread, zeroed every step and reduced after: three more
// sweeps over every body, which ate the second thread's gain.)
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
    walls_of(&c, 0, false);
    finish(c);
    return;
  }
  const auto t_count = static_cast<std::size_t>(nt);
  const std::size_t n_chunks = contact_chunks(np);
  chunks_.assign(n_chunks, ContactChunk{});
  contact_ranges_.resize(n_chunks);
  contact_threads_ = t_count;
  chunk_records_.resize(n_chunks);
  chunk_dissipation_.resize(n_chunks);
  chunk_rows_.resize(n_chunks);
  chunk_wall_force_.assign(n_chunks * nw, Vec2(0.0, 0.0));
  chunk_wall_stiffness_.assign(n_chunks * nw, 0.0);
  // Room for the most a chunk can spill, two loads a pair, so that the
  // loop never checks: a list grown in the loop (push_back) made the
  // threaded pass 18% slower (README.md "Threads"), for ~170 bytes per
  // disc saved at 10^5.
  if (chunk_spill_.size() < 2 * np + n_chunks) chunk_spill_.resize(2 * np + n_chunks);
  body_chunk_.resize(nb);
  Index lo = 0;
  for (std::size_t i = 0; i < n_chunks; ++i) {
    ContactChunk& c = chunks_[i];
    c.k0 = np * i / n_chunks;
    c.k1 = np * (i + 1) / n_chunks;
    c.own_lo = lo;
    if (i + 1 < n_chunks) {
      const Index first = pp_[c.k1].a;  // the next chunk's first pair
      lo = std::clamp(plain_ ? first : shapes_.body[static_cast<std::size_t>(first)], lo, static_cast<Index>(nb));
    } else {
      lo = static_cast<Index>(nb);
    }
    c.own_hi = lo;
    c.force = bodies_.force.data();
    c.moment = bodies_.moment.data();
    c.spill = chunk_spill_.data() + 2 * c.k0 + i;
    c.wall_force = chunk_wall_force_.data() + i * nw;
    c.wall_stiffness = chunk_wall_stiffness_.data() + i * nw;
    c.records = record ? &chunk_records_[i] : nullptr;
    c.dissipation = ctx.dissipation ? &chunk_dissipation_[i] : nullptr;
    c.rows = ctx.implicit ? &chunk_rows_[i] : nullptr;
    c.want_elastic = ctx.elastic_now;
    c.prefetch = prefetch;
    contact_ranges_[i] = {static_cast<std::size_t>(c.own_lo), static_cast<std::size_t>(c.own_hi), 0};
  }
  chunk_queue_.reset(n_chunks, t_count);
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = thread_index();
    for (std::ptrdiff_t i = chunk_queue_.take(t); i >= 0; i = chunk_queue_.take(t)) {
      const auto ci = static_cast<std::size_t>(i);
      ContactChunk& c = chunks_[ci];
      contact_ranges_[ci].thread = t;
      std::fill(bodies_.force.begin() + c.own_lo, bodies_.force.begin() + c.own_hi, Vec2(0.0, 0.0));
      std::fill(bodies_.moment.begin() + c.own_lo, bodies_.moment.begin() + c.own_hi, 0.0);
      std::fill(body_chunk_.begin() + c.own_lo, body_chunk_.begin() + c.own_hi, static_cast<std::uint16_t>(ci));
      if (c.records) c.records->clear();
      if (c.dissipation) c.dissipation->clear();
      if (c.rows) c.rows->clear();
      chunk_of(c);
    }
#pragma omp barrier
    for (const ContactChunk& from : chunks_)
      for (std::size_t i = 0; i < from.spilled; ++i) {
        const SpilledLoad& l = from.spill[i];
        const auto b = static_cast<std::size_t>(l.body);
        if (contact_ranges_[body_chunk_[b]].thread != t) continue;  // another thread's body
        bodies_.force[b] += l.force;
        bodies_.moment[b] += l.moment;
      }
    walls_of(chunks_.data(), t, true);
  }
  for (std::size_t i = 0; i < n_chunks; ++i) {
    const ContactChunk& c = chunks_[i];
    for (std::size_t w = 0; w < nw; ++w) {
      walls_.force[w] += c.wall_force[w];
      walls_.stiffness[w] += c.wall_stiffness[w];
    }
    // A row's record index was into its chunk's records.
    if (ctx.implicit) {
      const auto record_offset = static_cast<std::int64_t>(records_.size());
      for (DashpotRow& row : chunk_rows_[i]) {
        if (row.record >= 0) row.record += record_offset;
        rows_.push_back(row);
      }
    }
    if (record) records_.insert(records_.end(), chunk_records_[i].begin(), chunk_records_[i].end());
    if (ctx.dissipation)
      dissipation_.insert(dissipation_.end(), chunk_dissipation_[i].begin(), chunk_dissipation_[i].end());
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
          auto walls_of = [&](ContactChunk* chunks, std::size_t t, bool split) {
            if (split)
              wall_contacts<Law, kWork, kRecord, true>(table, h.pw, chunks, t);
            else
              wall_contacts<Law, kWork, kRecord, false>(table, h.pw, chunks, t);
          };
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

template <class Law, bool kWork, bool kRecord, bool kSplit>
void World::wall_contacts(const LawTable<Law>& table, std::vector<typename Law::History>& hist,
                          ContactChunk* chunks, std::size_t thread) {
  using History = typename Law::History;
  const std::size_t np = pw_.size();
  (void)thread;
  for (std::size_t k = 0; k < np; ++k) {
    const auto w = static_cast<std::size_t>(pw_[k].a);
    const auto s = static_cast<std::size_t>(pw_[k].b);
    const Index body = shapes_.body[s];
    ContactChunk* cp = chunks;
    if constexpr (kSplit) {
      const std::size_t ci = body_chunk_[static_cast<std::size_t>(body)];
      if (contact_ranges_[ci].thread != thread) continue;  // another thread's body
      cp = chunks + ci;
    }
    ContactChunk& chunk = *cp;
    const bool implicit = chunk.rows != nullptr;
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
    const Vec2 pt = contact_point_wall(c, rho, n);
    if (ov > settings_.max_overlap_ratio * r) [[unlikely]] {
      chunk.fail(-static_cast<Index>(w) - 1, static_cast<Index>(s), ov, r);  // thrown after the pass
    }
    const auto b = static_cast<std::size_t>(body);
    // Lever arm from B's centroid, velocity of B's material point relative
    // to the wall (kinematics.h).
    const WallContactMotion cm = wall_contact_motion(pt, walls_.vel[w], bodies_.pos[b], bodies_.vel[b], bodies_.omega[b]);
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
      chunk.records->push_back({-static_cast<Index>(w) - 1, static_cast<Index>(s), pt, n, ov, o.fn, o.ft, o.m, o.sliding,
                          Vec2(0.0, 0.0)});
    }
    if constexpr (Law::kHasMomentDashpot) {
      if (const double c_dash = Law::RollingPart::moment_dashpot(p.rolling); implicit && c_dash > 0.0) {
        const std::int64_t record = kRecord ? static_cast<std::int64_t>(chunk.records->size()) - 1 : -1;
        chunk.rows->push_back({-1, static_cast<Index>(b), c_dash, o.m, o.m_limit, in.w_rel, 0.0, record});
      }
    }
    if constexpr (kWork) {
      ContactWork& work = chunk.wall_work;
      work.slip += cw.slip;
      work.roll += cw.roll;
      work.visc += cw.visc;
      work.elastic += cw.elastic;
      if (chunk.dissipation && (cw.slip != 0.0 || cw.roll != 0.0)) chunk.dissipation->push_back({pt, t, cw.slip, cw.roll});
    }
  }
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
