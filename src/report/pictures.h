// Pictures of a result and of element distances, to look at rather than read: SVG for 2D models,
// ASCII PLY with per-face colours for 3D models (MeshLab, ParaView, OpenMesh read it).
//
// Outside the kernel (holdfast::report): the pictures only read a Model and what was chosen.
// Every writer draws onto a stream; the command line sends it through write_file_atomically.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/element_graph.h>
#include <holdfast/model.h>
#include <holdfast/quality.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace holdfast::report {

struct Rgb {
  unsigned char red = 0, green = 0, blue = 0;
  bool operator==(const Rgb& other) const {
    return red == other.red && green == other.green && blue == other.blue;
  }
};

// The colours of a result picture, shared by the 2D and 3D writers (and by tests that check them).
inline constexpr Rgb kChosenColour{209, 73, 91};     // chosen contacts, their cones, their triangles
inline constexpr Rgb kSampledColour{92, 158, 214};   // elements the search visited
inline constexpr Rgb kOtherColour{214, 218, 224};    // every other triangle (3D)
inline constexpr Rgb kCandidateColour{150, 160, 174};  // candidate dots not visited (2D)
inline constexpr Rgb kArrowColour{245, 166, 35};     // the fixture pins (3D contact normals)
inline constexpr Rgb kSourceColour{255, 255, 255};   // the element a distance map starts from
inline constexpr Rgb kUnreachableColour{128, 128, 128};  // elements no path reaches (another shell)

// What a picture of a set of contacts shows beside the model.
struct ResultPicture {
  std::string model_label;        // how the title names the model ("lshape.xy refined 2 times")
  std::string how;                // a second line: how the set was found; may be empty
  std::vector<Contact> contacts;  // the chosen contacts, numbered 1, 2, ... in this order
  std::vector<int> candidates;    // elements offering a candidate contact; empty = every element
  std::vector<int> sampled;       // elements the search visited (Result::visited_elements); may be empty
  double mu = 0.0;                // friction: 2D cones have the edges n +- mu t
  Quality quality;                // of the contacts, for the title
};

// "lshape.xy: m = 4, mu = 0.1, Q1 = 0.1234" (or "not force closure, signed Q1 = ..."), ASCII.
std::string result_title(const ResultPicture& picture);

// 2D: the contour, a dot at each candidate's centre (the visited ones in the sampled colour),
// each chosen contact numbered, with its friction cone (the edges n +- mu t, drawn inward) and a
// pin pushing along the inward normal; a title and a legend. About 600 px wide, fitted to the
// model's bounding box. Self-contained SVG 1.1. Throws std::invalid_argument for a 3D model.
void write_result_svg(const Model& model, const ResultPicture& picture, std::ostream& out);

// 3D: the mesh, face i being element i, coloured chosen, sampled or other (sampled only when the
// search did not visit every element: else it would colour the whole model), followed for each
// contact by an arrow (a thin shaft and a cone outside the surface whose tip touches the contact,
// pointing along the inward normal, as a fixture pin pushes; 60 faces) and a marker (a ball on
// the contact in the chosen colour, 20 faces), both sized to the model's bounding diagonal.
// Triangles face outward whatever the input's orientation. The title, the colours, each contact
// and where to write its number ("label 1 at x y z") are in the header's comments. Throws
// std::invalid_argument for a 2D model.
void write_result_ply(const Model& model, const ResultPicture& picture, std::ostream& out);

// Every element's graph distance from one element (the paper's figure 5).
struct DistanceMap {
  std::string model_label;
  int from = -1;
  Neighborhood neighborhood = Neighborhood::extended;
  DistanceKind kind = DistanceKind::euclidean;
  int dimension = 3;              // of the model: segments or triangles
  std::vector<double> distances;  // per element; infinity where no path reaches

  double largest_finite() const;
  std::string title() const;     // "pawn-312.off: distance from triangle 40" (or segment)
  std::string subtitle() const;  // what a step costs and which elements are neighbours
};

// Throws std::invalid_argument when `from` is not an element of `model`.
DistanceMap distance_map(const Model& model, int from, Neighborhood neighborhood, DistanceKind kind,
                         std::string model_label);

// The colour scale of distance maps, t in [0, 1] (clamped): 0 = near (dark blue-violet), 1 = far
// (yellow), through blue and green. Its luminance grows with t, so it reads in grey too.
Rgb scale_colour(double t);
// An element's colour on the map: the source white, the unreachable grey, the others on the
// scale from 0 to the largest finite distance.
Rgb distance_colour(const DistanceMap& map, int element);

// 2D: every segment drawn thick in its distance's colour, the source white and labelled, and a
// colour bar with its distances. Throws std::invalid_argument for a 3D model.
void write_distance_map_svg(const Model& model, const DistanceMap& map, std::ostream& out);
// 3D: the mesh with each face in its distance's colour; the scale (distance and colour of each
// stop) in the header's comments. Throws std::invalid_argument for a 2D model.
void write_distance_map_ply(const Model& model, const DistanceMap& map, std::ostream& out);

// Characters that XML gives a meaning (& < > " ') written as entities.
std::string xml_escaped(const std::string& text);

}  // namespace holdfast::report
