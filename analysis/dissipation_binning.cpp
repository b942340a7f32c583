#include "analysis/dissipation_binning.h"

#include "core/threads.h"

namespace sb {

namespace {

// The polar binning's parts: the list cut in kParts, a number that does
// not depend on the threads, each part summed on its own and the parts
// added in order, so that the histogram is the same at any thread count
// from two on. The calling thread, which also bins the whole map, takes
// the first part (kFirstParts): where the two threads' work comes out
// even with the map at ~6 ns a contact and the polar binning at ~8
// (PolarAccumulator::add; before it, at ~40 ns, the first thread took 4
// of the 10 parts); the other threads share the rest.
constexpr std::size_t kParts = 10;
constexpr std::size_t kFirstParts = 1;

double work_of(const ContactDissipation& c) { return c.slip + c.roll; }  // J, 001 §4.3

}  // namespace

void DissipationBinning::add(const std::vector<ContactDissipation>& d, DissipationMap* map, PolarAccumulator* polar,
                             int threads) {
  // A short list on one thread (core/threads.h: the binning costs ~30 ns
  // a contact, as the contact loop's pairs).
  const int nt = polar ? threads_for(d.size(), threads) : 1;
  if (nt <= 1) {
    for (const ContactDissipation& c : d) {
      if (map) map->add(c.point, work_of(c));
      if (polar) polar->add(c.tangent, work_of(c));
    }
    return;
  }
  const auto t_count = static_cast<std::size_t>(nt);
  if (parts_.size() != kParts || parts_[0].sectors() != polar->sectors())
    parts_.assign(kParts, PolarAccumulator(polar->sectors()));
  // Part p bins the list's [n p / kParts, n (p + 1) / kParts); thread t
  // bins the parts [first_part(t), first_part(t + 1)).
  const std::size_t n = d.size();
  auto first_part = [&](std::size_t t) {
    return t == 0 ? 0 : kFirstParts + (kParts - kFirstParts) * (t - 1) / (t_count - 1);
  };
  failed_.assign(t_count, nullptr);
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = thread_index();
    try {
      if (t == 0 && map)
        for (const ContactDissipation& c : d) map->add(c.point, work_of(c));
      for (std::size_t p = first_part(t); p < first_part(t + 1); ++p) {
        PolarAccumulator& part = parts_[p];
        part.clear();
        for (std::size_t i = n * p / kParts; i < n * (p + 1) / kParts; ++i) part.add(d[i].tangent, work_of(d[i]));
      }
    } catch (...) {
      failed_[t] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed_)
    if (e) std::rethrow_exception(e);
  for (const PolarAccumulator& part : parts_) polar->add_sums(part);
}

}  // namespace sb
