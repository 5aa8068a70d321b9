#include "osmag/geometry/box_pairs.hpp"

#include <CGAL/Bbox_2.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

namespace osmag::geometry {

std::vector<std::pair<std::size_t, std::size_t>> intersecting_pairs(const std::vector<Box>& boxes) {
    using BoxHandle = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
    std::vector<BoxHandle> handles;
    handles.reserve(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (boxes[i].empty()) continue;
        handles.emplace_back(CGAL::Bbox_2(boxes[i].min_x, boxes[i].min_y, boxes[i].max_x, boxes[i].max_y), i);
    }
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    // CLOSED: boxes that only touch still pair (adjacent rooms share a wall).
    CGAL::box_self_intersection_d(
        handles.begin(), handles.end(),
        [&pairs](const BoxHandle& l, const BoxHandle& r) {
            pairs.emplace_back(std::min(l.info(), r.info()), std::max(l.info(), r.info()));
        },
        std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED);
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

}  // namespace osmag::geometry
