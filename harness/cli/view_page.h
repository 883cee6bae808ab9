// The interactive viewer page (`randcuts view`, and `run`'s view.html): the
// C++ side gathers a result folder's data (mesh, partition function, ranked
// cuts, segmentations, metrics, provenance) into JSON and embeds it in the
// page that the build bundled from viewer/ (three.js); everything the page
// shows is computed in the page.
#pragma once

#include "algorithms/framework/provenance.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace randcuts {

class Registry;

// Above this many faces the page draws a decimation of the mesh (view_display.h):
// 200,000 faces is about a 6.5 MB page that software WebGL still orbits.
constexpr int kDefaultDisplayFaces = 200000;

struct ViewOptions {
  std::string results;               // a result folder (run, partition, cuts, segment, eval) or one file of it
  std::string mesh;                  // the mesh; default: the input recorded in the results' metadata
  std::string compare;               // a second result folder on the same mesh, shown side by side
  std::vector<std::string> segs;     // more segmentations of the mesh to compare (e.g. human ones)
  std::string model;                 // eval folder: the model's name ("" = the first evaluated)
  std::vector<std::string> methods;  // eval folder: the rows to show (default: every method, then Human)
  std::string title;
  int display_faces = kDefaultDisplayFaces;  // the page draws a decimation above this; 0 = always the input mesh
};

// `--display-faces N` of `view` and `run` (0 = the full mesh, else >= 4).
void add_display_faces_option(CLI::App& command, int& display_faces);

// Gathers the page's data. Throws IoError / FormatError naming the file.
Json gather_view_data(const ViewOptions& options, const Registry& registry);

// Where the page template is: $RANDCUTS_VIEWER_TEMPLATE, the build tree, the
// installed data folder; "" when the build had no Node.js (viewer disabled).
std::string viewer_template_path();

// The page: the template with `data` embedded. Throws IoError when the
// template is missing.
std::string view_page(const Json& data);

// Default output of `view` for `results` and its gathered `data`:
// <folder>/view.html, or <folder>/view-<model>.html for an eval folder.
std::string default_view_path(const ViewOptions& options, const Json& data);

}  // namespace randcuts
