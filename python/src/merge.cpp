// osmag.merge (`osmag merge`): maps as one, ids, references, osmAG:ids, names and the root
// reconciled, nodes of different inputs within `snap` metres joined.
#include <cmath>

#include "bindings.hpp"
#include "osmag/merge/merge.hpp"

namespace osmag::python {
namespace {

std::shared_ptr<model::Map> merge_maps(const py::sequence& maps, double snap) {
    if (!(snap >= 0) || !std::isfinite(snap) || snap > 1.0) throw py::value_error("snap must be in [0, 1] metres");
    std::vector<std::shared_ptr<model::Map>> held;
    for (const auto& item : maps) {
        if (!py::isinstance<model::Map>(item)) throw py::type_error("merge() takes a list of osmag.Map");
        held.push_back(item.cast<std::shared_ptr<model::Map>>());
    }
    if (held.size() < 2) throw py::value_error("merge() needs at least two maps");
    io::Document document;
    {
        py::gil_scoped_release release;
        std::vector<merge::MergeInput> inputs;
        for (const auto& map : held) inputs.push_back({map->path, &map->document, &map->graph});
        auto result = merge::merge_documents(inputs);
        merge::consolidate_nodes(result, {snap});
        document = std::move(result.document);
    }
    return map_from_document(std::move(document), "<merged>");
}

}  // namespace

void bind_merge(py::module_& m) {
    m.def("merge", &merge_maps, py::arg("maps"), py::kw_only(), py::arg("snap") = 0.05,
          "Several maps as one (as `osmag merge`): the first one's root and layout kept, later ids renumbered "
          "where they collide, references rewritten, nodes within snap metres joined.");
}

}  // namespace osmag::python
