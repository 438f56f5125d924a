#include "qhull_reference.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>

namespace graspkit::testing {

QhullAnswer qhull_epsilon(const std::vector<geometry::Point6>& wrenches) {
  QhullAnswer answer{"degenerate", 0, 0};
  if (wrenches.size() < 7) return answer;
  std::vector<coordT> points;
  for (const auto& w : wrenches) points.insert(points.end(), w.data(), w.data() + 6);
  FILE* devnull = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, devnull);
  char flags[] = "qhull Qt FA";
  const int code = qh_new_qhull(qh, 6, int(wrenches.size()), points.data(), False, flags, nullptr, devnull);
  if (code == 0) {
    facetT* facet;
    double nearest = 1e300;
    bool outside = false;
    FORALLfacets {
      if (facet->offset > 0) outside = true;
      nearest = std::min(nearest, -facet->offset);
    }
    answer.volume = qh->totvol;
    answer.status = outside ? "not_fc" : "ok";
    answer.epsilon = outside ? 0 : nearest;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(devnull);
  return answer;
}

}  // namespace graspkit::testing
