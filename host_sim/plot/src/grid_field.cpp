#include "pide/plot/grid_field.hpp"

#include <stdexcept>

namespace pide::plot {

namespace {

void check_increasing(const std::vector<double>& nodes, const char* name) {
    if (nodes.empty()) throw std::invalid_argument(std::string("grid field: no ") + name + " nodes");
    for (std::size_t i = 1; i < nodes.size(); ++i) {
        if (!(nodes[i] > nodes[i - 1])) {
            throw std::invalid_argument(std::string("grid field: ") + name + " nodes are not increasing");
        }
    }
}

std::vector<std::size_t> kept_indices(std::size_t count, std::size_t max_count) {
    std::vector<std::size_t> kept;
    const std::size_t stride = max_count < 2 || count <= max_count ? 1 : (count - 1 + max_count - 2) / (max_count - 1);
    for (std::size_t i = 0; i < count; i += stride) kept.push_back(i);
    if (kept.back() != count - 1) kept.push_back(count - 1);
    return kept;
}

}  // namespace

void GridField::validate() const {
    check_increasing(horizontal, "horizontal");
    check_increasing(vertical, "vertical");
    if (values.size() != horizontal.size() * vertical.size()) {
        throw std::invalid_argument("grid field: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(horizontal.size()) + " x " + std::to_string(vertical.size()) +
                                    " nodes");
    }
}

GridField GridField::thinned(std::size_t max_h, std::size_t max_v) const {
    validate();
    const std::vector<std::size_t> hs = kept_indices(horizontal.size(), max_h);
    const std::vector<std::size_t> vs = kept_indices(vertical.size(), max_v);
    GridField out;
    for (const std::size_t h : hs) out.horizontal.push_back(horizontal[h]);
    for (const std::size_t v : vs) out.vertical.push_back(vertical[v]);
    out.values.reserve(hs.size() * vs.size());
    for (const std::size_t h : hs) {
        for (const std::size_t v : vs) out.values.push_back(at(h, v));
    }
    return out;
}

std::vector<double> cell_edges(const std::vector<double>& nodes) {
    std::vector<double> edges;
    if (nodes.empty()) return edges;
    if (nodes.size() == 1) return {nodes[0] - 0.5, nodes[0] + 0.5};
    edges.push_back(nodes[0] - 0.5 * (nodes[1] - nodes[0]));
    for (std::size_t i = 1; i < nodes.size(); ++i) edges.push_back(0.5 * (nodes[i - 1] + nodes[i]));
    const std::size_t n = nodes.size();
    edges.push_back(nodes[n - 1] + 0.5 * (nodes[n - 1] - nodes[n - 2]));
    return edges;
}

}  // namespace pide::plot
