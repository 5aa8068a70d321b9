// A program outside the project that loads a map through the installed package.
#include <iostream>

#include <osmag/io/reader.hpp>
#include <osmag/model/area_graph.hpp>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    auto result = osmag::io::read_file(argv[1]);
    auto graph = osmag::model::AreaGraph::build(result.document, result.diagnostics);
    std::cout << "areas: " << graph.areas().size() << " passages: " << graph.passages().size() << "\n";
    return 0;
}
