#include "analysis/dissipation_binning.h"

#include "core/threads.h"

namespace sb {

namespace {

// The polar binning's parts: the list cut in kParts, a number that does
// not depend on the threads, each part summed on its own and the parts
// added in order, so that the histogram is the same at any thread count
// from two on. With a map, the calling thread bins the whole map and the
// other threads share the parts: in a 001 disc case's shearing step the
// map (bin_map) and the polar binning (PolarAccumulator::add) take about
// the same time, 4.5% and 4.1% of the samples on one thread (before add
// lost atan2, at 40 ns a contact, the first thread also took 4 of the 10
// parts). Without a map every thread shares them.
constexpr std::size_t kParts = 10;

double work_of(const ContactDissipation& c) { return c.slip + c.roll; }  // J, 001 §4.3

// The map's pixels are out of cache after the contact pass (its loads
// were two thirds of the binning's time in a 001 disc case): each is
// asked for kAhead contacts before it is added to, in a loop of its own.
void bin_map(const std::vector<ContactDissipation>& d, DissipationMap& map) {
  constexpr std::size_t kAhead = 16;
  const std::size_t n = d.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) map.prefetch(d[i + kAhead].point);
    map.add(d[i].point, work_of(d[i]));
  }
}

}  // namespace

void DissipationBinning::add(const std::vector<ContactDissipation>& d, DissipationMap* map, PolarAccumulator* polar,
                             int threads) {
  // A short list on one thread (core/threads.h; the binning costs ~10-15
  // ns a contact).
  const int nt = polar ? threads_for(d.size(), threads) : 1;
  if (nt <= 1) {
    if (map) bin_map(d, *map);
    if (polar)
      for (const ContactDissipation& c : d) polar->add(c.tangent, work_of(c));
    return;
  }
  const auto t_count = static_cast<std::size_t>(nt);
  if (parts_.size() != kParts || parts_[0].sectors() != polar->sectors())
    parts_.assign(kParts, PolarAccumulator(polar->sectors()));
  // Part p bins the list's [n p / kParts, n (p + 1) / kParts); the
  // threads from `first` on share the parts evenly, thread t the parts
  // [first_part(t), first_part(t + 1)).
  const std::size_t n = d.size();
  const std::size_t first = map ? 1 : 0;  // thread 0 bins the map
  auto first_part = [&](std::size_t t) { return t <= first ? 0 : kParts * (t - first) / (t_count - first); };
  failed_.assign(t_count, nullptr);
#pragma omp parallel num_threads(nt)
  {
    const std::size_t t = thread_index();
    try {
      if (t == 0 && map) bin_map(d, *map);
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
