// Pictures (src/report/pictures.h and --svg, --ply, --distance-map): every SVG is well-formed
// XML (a strict little parser here, sharing nothing with the writer) with the SVG root, viewBox
// and the chosen contacts numbered with their cones; every PLY reads through OpenMesh with the
// chosen faces in the chosen colour; a distance map's colours follow distances computed here by
// breadth-first search; wrong dimensions are refused and leave no file behind.
#include "test_ply.h"
#include "test_support.h"
#include "test_xml.h"

#include <holdfast/model_io.h>
#include <report/pictures.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace holdfast;
using namespace holdfast::test;
using namespace holdfast::test::xml;

namespace {


std::vector<Eigen::Vector2d> parse_points(const std::string& text) {
  std::vector<Eigen::Vector2d> points;
  std::string copy = text;
  std::replace(copy.begin(), copy.end(), ',', ' ');
  std::istringstream in(copy);
  double x = 0, y = 0;
  while (in >> x >> y) points.emplace_back(x, y);
  return points;
}

double attribute_number(const XmlElement& e, const std::string& key) { return std::stod(e.attributes.at(key)); }

// Even-odd rule: is `p` inside the closed polygon?
bool inside_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

report::Rgb parse_hex(const std::string& text) {
  EXPECT_EQ(text.size(), 7u) << text;
  EXPECT_EQ(text[0], '#') << text;
  const unsigned long value = std::stoul(text.substr(1), nullptr, 16);
  return {static_cast<unsigned char>(value >> 16), static_cast<unsigned char>((value >> 8) & 0xff),
          static_cast<unsigned char>(value & 0xff)};
}

double luminance(const report::Rgb& c) { return 0.2126 * c.red + 0.7152 * c.green + 0.0722 * c.blue; }

// The SVG root: the SVG namespace, version 1.1, a viewBox starting at the origin.
void expect_svg_root(const XmlElement& root) {
  EXPECT_EQ(root.name, "svg");
  EXPECT_EQ(root.attributes.count("xmlns") ? root.attributes.at("xmlns") : "", "http://www.w3.org/2000/svg");
  EXPECT_EQ(root.attributes.count("version") ? root.attributes.at("version") : "", "1.1");
  ASSERT_TRUE(root.attributes.count("viewBox"));
  std::istringstream box(root.attributes.at("viewBox"));
  double x = -1, y = -1, width = 0, height = 0;
  box >> x >> y >> width >> height;
  EXPECT_EQ(x, 0);
  EXPECT_EQ(y, 0);
  EXPECT_EQ(width, 600);
  EXPECT_GT(height, 200);
  EXPECT_EQ(attribute_number(root, "width"), width);
  EXPECT_EQ(attribute_number(root, "height"), height);
  // Self-contained: nothing fetched from elsewhere.
  const auto external = find_all(root, [](const XmlElement& e) {
    return e.name == "image" || e.name == "script" || e.name == "use" || e.attributes.count("xlink:href") ||
           e.attributes.count("href");
  });
  EXPECT_TRUE(external.empty());
}

report::Rgb face_colour(const Mesh& mesh, int face) {
  const auto colour = mesh.color(mesh.face_handle(face));
  return {colour[0], colour[1], colour[2]};
}

std::string write_to_string(const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

report::ResultPicture picture_of(const Model& model, const std::vector<int>& elements, double mu,
                                 const std::vector<int>& sampled = {}) {
  report::ResultPicture picture;
  picture.model_label = "test & <model>";
  picture.how = "by hand";
  for (int e : elements) picture.contacts.push_back({model.centre(e), model.inward_normal(e), e});
  picture.sampled = sampled;
  picture.mu = mu;
  picture.quality.force_closure = true;
  picture.quality.q1 = 0.125;
  return picture;
}

// Discrete distances over triangles sharing an edge, by breadth-first search on the triangles.
std::vector<int> edge_neighbour_steps(const Model& model, int from) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int t = 0; t < model.element_count(); ++t) {
    const auto& tri = model.triangles()[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) edge_faces[std::minmax(tri[k], tri[(k + 1) % 3])].push_back(t);
  }
  std::vector<int> steps(static_cast<std::size_t>(model.element_count()), -1);
  std::deque<int> queue{from};
  steps[static_cast<std::size_t>(from)] = 0;
  while (!queue.empty()) {
    const int t = queue.front();
    queue.pop_front();
    const auto& tri = model.triangles()[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      for (int other : edge_faces[std::minmax(tri[k], tri[(k + 1) % 3])]) {
        if (steps[static_cast<std::size_t>(other)] < 0) {
          steps[static_cast<std::size_t>(other)] = steps[static_cast<std::size_t>(t)] + 1;
          queue.push_back(other);
        }
      }
    }
  }
  return steps;
}

// Nearer never lighter: for every pair with d_i < d_j, colour i is not lighter than colour j
// (the scale's luminance grows with distance; 1 unit of slack for 8-bit rounding).
template <typename Distance>
void expect_colours_follow(const std::vector<Distance>& distance, const std::vector<report::Rgb>& colour, int from) {
  for (std::size_t i = 0; i < distance.size(); ++i) {
    if (static_cast<int>(i) == from) continue;
    for (std::size_t j = 0; j < distance.size(); ++j) {
      if (static_cast<int>(j) == from || !(distance[i] < distance[j])) continue;
      ASSERT_LE(luminance(colour[i]), luminance(colour[j]) + 1.0)
          << "element " << i << " at " << distance[i] << " is lighter than element " << j << " at " << distance[j];
    }
  }
}

}  // namespace

TEST(Pictures, TheXmlCheckerRejectsWhatIsNotWellFormed) {
  EXPECT_NO_THROW(parse_xml("<?xml version=\"1.0\"?>\n<svg a=\"1\"><g><text>a &amp; b</text></g><rect/></svg>\n"));
  for (const char* bad : {"<svg><g></svg>", "<svg a=\"1\" a=\"2\"/>", "<svg a=1/>", "<svg>a & b</svg>",
                          "<svg></svg><svg/>", "<svg><text>&nbsp;</text></svg>", "<svg a=\"<\"/>", "<svg"}) {
    EXPECT_THROW(parse_xml(bad), std::runtime_error) << bad;
  }
}

TEST(Pictures, ResultSvgShowsTheContactsNumberedWithTheirCones) {
  const Model model = refine(load_model(dataset("lshape.xy")), 2);
  const std::vector<int> chosen{3, 10, 17, 22};
  const double mu = 0.3;
  const auto picture = picture_of(model, chosen, mu, {0, 3, 5, 10, 17, 20, 22});
  const std::string svg = write_to_string([&](std::ostream& out) { report::write_result_svg(model, picture, out); });
  const XmlElement root = parse_xml(svg);
  expect_svg_root(root);

  // The title names the model (escaped in the file, itself again once parsed) and the settings.
  const auto titles = find_all(root, [](const XmlElement& e) { return e.name == "title"; });
  ASSERT_EQ(titles.size(), 1u);
  EXPECT_TRUE(contains(titles[0]->text, "test & <model>: m = 4, mu = 0.3, Q1 = 0.125")) << titles[0]->text;
  EXPECT_TRUE(contains(all_text(root), "test & <model>: m = 4")) << "the title is drawn too";

  const XmlElement* contour = find_id(root, "contour");
  ASSERT_NE(contour, nullptr);
  const auto outline = parse_points(contour->attributes.at("points"));
  ASSERT_EQ(outline.size(), static_cast<std::size_t>(model.vertex_count()));

  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const XmlElement* group = find_id(root, "contact-" + std::to_string(i + 1));
    ASSERT_NE(group, nullptr) << "contact " << i + 1;
    const auto numbers = find_all(*group, [](const XmlElement& e) { return e.name == "text" && has_class(e, "number"); });
    ASSERT_EQ(numbers.size(), 1u);
    EXPECT_EQ(numbers[0]->text, std::to_string(i + 1));
    EXPECT_TRUE(contains(all_text(root), std::to_string(i + 1) + " = segment " + std::to_string(chosen[i])));

    // Two cone edges from the contact, apart by the cone's full angle 2 atan(mu), pointing inward.
    const auto edges = find_all(*group, [](const XmlElement& e) { return e.name == "line" && has_class(e, "cone-edge"); });
    ASSERT_EQ(edges.size(), 2u);
    const Eigen::Vector2d apex(attribute_number(*edges[0], "x1"), attribute_number(*edges[0], "y1"));
    const Eigen::Vector2d apex2(attribute_number(*edges[1], "x1"), attribute_number(*edges[1], "y1"));
    EXPECT_LT((apex - apex2).norm(), 0.02);
    const Eigen::Vector2d a = Eigen::Vector2d(attribute_number(*edges[0], "x2"), attribute_number(*edges[0], "y2")) - apex;
    const Eigen::Vector2d b = Eigen::Vector2d(attribute_number(*edges[1], "x2"), attribute_number(*edges[1], "y2")) - apex;
    EXPECT_NEAR(std::acos(a.normalized().dot(b.normalized())), 2 * std::atan(mu), 2e-3);
    EXPECT_TRUE(inside_polygon(outline, apex + 0.5 * (a + b))) << "cone " << i + 1 << " is drawn outward";
    // The pin pushes from outside.
    const auto pins = find_all(*group, [](const XmlElement& e) { return e.name == "line" && has_class(e, "pin"); });
    ASSERT_EQ(pins.size(), 1u);
    EXPECT_FALSE(inside_polygon(outline, {attribute_number(*pins[0], "x1"), attribute_number(*pins[0], "y1")}));
    // The apex is the contact: the segment's midpoint, on the drawn contour between its ends.
    const auto ends = model.element_vertices(chosen[i]);
    const Eigen::Vector2d mid = 0.5 * (outline[static_cast<std::size_t>(ends[0])] + outline[static_cast<std::size_t>(ends[1])]);
    EXPECT_LT((apex - mid).norm(), 0.02);
  }
  EXPECT_EQ(find_id(root, "contact-5"), nullptr);

  // One dot per candidate; the visited ones in the sampled colour.
  for (int e = 0; e < model.element_count(); ++e) {
    const XmlElement* dot = find_id(root, "candidate-" + std::to_string(e));
    ASSERT_NE(dot, nullptr) << e;
    const bool visited = std::set<int>{0, 3, 5, 10, 17, 20, 22}.count(e) > 0;
    EXPECT_EQ(parse_hex(dot->attributes.at("fill")), visited ? report::kSampledColour : report::kCandidateColour) << e;
  }
}

TEST(Pictures, FrictionlessConesCloseAndContactsFromAFileAreNamedByPoint) {
  const Model model = load_model(dataset("square.xy"));
  auto picture = picture_of(model, {0, 1, 2, 3}, 0.0);
  picture.contacts[2].element = -1;
  picture.quality.force_closure = false;
  picture.quality.signed_q1 = -0.5;
  const XmlElement root =
      parse_xml(write_to_string([&](std::ostream& out) { report::write_result_svg(model, picture, out); }));
  expect_svg_root(root);
  EXPECT_TRUE(contains(all_text(root), "not force closure (signed Q1 = -0.5)"));
  EXPECT_TRUE(contains(all_text(root), "2 = segment 1,  3 = (0.5, 1),  4 = segment 3")) << all_text(root);
  const auto edges = find_all(*find_id(root, "contact-1"), [](const XmlElement& e) { return has_class(e, "cone-edge"); });
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0]->attributes.at("x2"), edges[1]->attributes.at("x2"));
  EXPECT_EQ(edges[0]->attributes.at("y2"), edges[1]->attributes.at("y2"));
}

TEST(Pictures, ResultPlyReadsThroughOpenMeshWithTheChosenFacesColoured) {
  const Model model = load_model(dataset("pawn-312.off"));
  const std::vector<int> chosen{4, 50, 120, 200, 260, 301, 307};
  const std::vector<int> sampled{1, 4, 9, 50, 77, 120, 150, 200, 260, 301, 307};
  const auto picture = picture_of(model, chosen, 0.2, sampled);
  const std::string path = temp_dir() + "/pawn.ply";
  write_file_atomically(path, [&](std::ostream& out) { report::write_result_ply(model, picture, out); });
  EXPECT_TRUE(contains(read_text(path), "comment holdfast result picture: test & <model>: m = 7, mu = 0.2, Q1 = 0.125"));

  const Mesh mesh = read_coloured_ply(path);
  const int faces_per_arrow = 60, faces_per_contact = faces_per_arrow + 20;  // the arrow, then the marker
  ASSERT_EQ(static_cast<int>(mesh.n_faces()), model.element_count() + faces_per_contact * static_cast<int>(chosen.size()));
  for (int e = 0; e < model.element_count(); ++e) {
    const bool is_chosen = std::count(chosen.begin(), chosen.end(), e) > 0;
    const bool is_sampled = std::count(sampled.begin(), sampled.end(), e) > 0;
    const report::Rgb expected =
        is_chosen ? report::kChosenColour : is_sampled ? report::kSampledColour : report::kOtherColour;
    ASSERT_EQ(face_colour(mesh, e), expected) << "face " << e;
  }
  // Each arrow lies outside the surface, behind its contact along the inward normal, its tip on
  // the contact; the arrows are in the arrow colour.
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const Eigen::Vector3d& p = model.centre(chosen[k]);
    const Eigen::Vector3d& n = model.inward_normal(chosen[k]);
    double closest = 1e300, farthest = 0;
    for (int f = 0; f < faces_per_arrow; ++f) {
      const auto face = mesh.face_handle(model.element_count() + static_cast<int>(k) * faces_per_contact + f);
      EXPECT_EQ(face_colour(mesh, face.idx()), report::kArrowColour);
      for (const auto vertex : mesh.fv_range(face)) {
        const auto q = mesh.point(vertex);
        const Eigen::Vector3d v(q[0], q[1], q[2]);
        EXPECT_LE((v - p).dot(n), 1e-6);
        closest = std::min(closest, (v - p).norm());
        farthest = std::max(farthest, (v - p).norm());
      }
    }
    EXPECT_LT(closest, 1e-6) << "arrow " << k << " does not touch its contact";
    EXPECT_GT(farthest, 0.05) << "arrow " << k << " is too small to see";
  }
}

TEST(Pictures, PlyTrianglesFaceOutwardWhateverTheInputOrientation) {
  for (const Model& model : {load_model(dataset("tetrahedron.off")), test::reversed(load_model(dataset("tetrahedron.off")))}) {
    const std::string path = temp_dir() + "/tet" + std::to_string(model.reversed()) + ".ply";
    write_file_atomically(path, [&](std::ostream& out) { report::write_result_ply(model, picture_of(model, {0}, 0.1), out); });
    const Mesh mesh = read_coloured_ply(path);
    for (int e = 0; e < model.element_count(); ++e) {
      std::vector<Eigen::Vector3d> corners;
      for (const auto vertex : mesh.fv_range(mesh.face_handle(e))) {
        const auto q = mesh.point(vertex);
        corners.emplace_back(q[0], q[1], q[2]);
      }
      ASSERT_EQ(corners.size(), 3u);
      const Eigen::Vector3d normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
      EXPECT_LT(normal.dot(model.inward_normal(e)), 0) << "face " << e << (model.reversed() ? " (reversed input)" : "");
    }
  }
}

TEST(Pictures, WrongDimensionIsRefused) {
  const Model flat = load_model(dataset("square.xy"));
  const Model solid = load_model(dataset("cube.off"));
  std::ostringstream out;
  EXPECT_THROW(report::write_result_svg(solid, picture_of(solid, {0}, 0.1), out), std::invalid_argument);
  EXPECT_THROW(report::write_result_ply(flat, picture_of(flat, {0}, 0.1), out), std::invalid_argument);
  const auto flat_map = report::distance_map(flat, 0, Neighborhood::extended, DistanceKind::discrete, "square");
  const auto solid_map = report::distance_map(solid, 0, Neighborhood::extended, DistanceKind::discrete, "cube");
  EXPECT_THROW(report::write_distance_map_svg(solid, solid_map, out), std::invalid_argument);
  EXPECT_THROW(report::write_distance_map_ply(flat, flat_map, out), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
  EXPECT_THROW(report::distance_map(solid, 12, Neighborhood::extended, DistanceKind::discrete, "cube"), std::invalid_argument);
}

TEST(Pictures, TheScaleGrowsLighterFromNearToFar) {
  double previous = -1;
  for (int i = 0; i <= 100; ++i) {
    const double now = luminance(report::scale_colour(i / 100.0));
    EXPECT_GT(now, previous) << i;
    previous = now;
  }
  EXPECT_EQ(report::scale_colour(-1), report::scale_colour(0));
  EXPECT_EQ(report::scale_colour(2), report::scale_colour(1));
}

TEST(Pictures, DistanceMapPlyColoursFollowTheDistances) {
  const Model model = load_model(dataset("pawn-312.off"));
  const int from = 100;
  const std::vector<int> steps = edge_neighbour_steps(model, from);
  const auto map = report::distance_map(model, from, Neighborhood::standard, DistanceKind::discrete, "pawn-312.off");
  const std::string path = temp_dir() + "/map.ply";
  write_file_atomically(path, [&](std::ostream& out) { report::write_distance_map_ply(model, map, out); });
  const Mesh mesh = read_coloured_ply(path);
  ASSERT_EQ(static_cast<int>(mesh.n_faces()), model.element_count());
  std::vector<report::Rgb> colours;
  for (int e = 0; e < model.element_count(); ++e) colours.push_back(face_colour(mesh, e));
  EXPECT_EQ(colours[from], report::kSourceColour);
  expect_colours_follow(steps, colours, from);
  const int farthest = static_cast<int>(std::max_element(steps.begin(), steps.end()) - steps.begin());
  EXPECT_EQ(colours[static_cast<std::size_t>(farthest)], report::scale_colour(1.0));
  const int neighbour = static_cast<int>(std::find(steps.begin(), steps.end(), 1) - steps.begin());
  EXPECT_LT(luminance(colours[static_cast<std::size_t>(neighbour)]), luminance(report::scale_colour(0.25)));
  EXPECT_TRUE(contains(read_text(path), "comment scale 0 68 1 84 steps"));

  // The extended neighbourhood has shorter paths: the farthest triangle is fewer steps away.
  const auto extended = report::distance_map(model, from, Neighborhood::extended, DistanceKind::discrete, "pawn");
  EXPECT_LT(extended.largest_finite(), map.largest_finite());
  EXPECT_EQ(map.largest_finite(), *std::max_element(steps.begin(), steps.end()));
}

TEST(Pictures, DistanceMapSvgColoursFollowTheDistances) {
  const Model model = load_model(dataset("ellipse-2x1-400.xy"));
  const int n = model.element_count(), from = 37;
  std::vector<int> steps;
  for (int e = 0; e < n; ++e) steps.push_back(std::min(std::abs(e - from), n - std::abs(e - from)));
  const auto map = report::distance_map(model, from, Neighborhood::extended, DistanceKind::discrete, "ellipse");
  const XmlElement root =
      parse_xml(write_to_string([&](std::ostream& out) { report::write_distance_map_svg(model, map, out); }));
  expect_svg_root(root);
  std::vector<report::Rgb> colours;
  for (int e = 0; e < n; ++e) {
    const XmlElement* segment = find_id(root, "segment-" + std::to_string(e));
    ASSERT_NE(segment, nullptr) << e;
    colours.push_back(parse_hex(segment->attributes.at("stroke")));
  }
  EXPECT_EQ(colours[from], report::kSourceColour);
  expect_colours_follow(steps, colours, from);
  EXPECT_NE(find_id(root, "colour-bar"), nullptr);
  const auto stops = find_all(root, [](const XmlElement& e) { return e.name == "stop"; });
  ASSERT_GE(stops.size(), 2u);
  EXPECT_EQ(parse_hex(stops.front()->attributes.at("stop-color")), report::scale_colour(0));
  EXPECT_EQ(parse_hex(stops.back()->attributes.at("stop-color")), report::scale_colour(1));
  EXPECT_TRUE(contains(all_text(root), std::to_string(n / 2))) << "the bar's largest tick is the farthest step";
}

// --- The command line ---------------------------------------------------------------------------

TEST(PicturesCli, SearchSvgShowsTheChosenElements) {
  const std::string dir = temp_dir();
  const std::string svg = dir + "/lshape.svg";
  const auto run = run_cli({"search", dataset("lshape.xy"), "--refine", "2", "--points", "4", "--mu", "0.2",
                            "--starts", "closest", "--max-visited", "20", "--svg", svg, "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  const auto elements = json["elements"].get<std::vector<int>>();
  const XmlElement root = parse_xml(read_text(svg));
  expect_svg_root(root);
  const std::string text = all_text(root);
  EXPECT_TRUE(contains(text, "lshape.xy refined 2 times: m = 4, mu = 0.2")) << text;
  EXPECT_TRUE(contains(text, "swap search")) << text;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    EXPECT_NE(find_id(root, "contact-" + std::to_string(i + 1)), nullptr);
    EXPECT_TRUE(contains(text, std::to_string(i + 1) + " = segment " + std::to_string(elements[i]))) << text;
  }
  // Visited: 20 dots of one walk in the sampled colour.
  const auto visited = find_all(root, [](const XmlElement& e) {
    return e.name == "circle" && e.attributes.count("id") && e.attributes.at("id").rfind("candidate-", 0) == 0 &&
           parse_hex(e.attributes.at("fill")) == report::kSampledColour;
  });
  EXPECT_EQ(visited.size(), 20u);
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"lshape.svg"});
}

TEST(PicturesCli, SearchPlyColoursTheChosenAndVisitedTriangles) {
  const std::string dir = temp_dir();
  const std::string ply = dir + "/pawn.ply";
  const auto run = run_cli({"search", dataset("pawn-312.off"), "--points", "7", "--starts", "closest",
                            "--max-visited", "40", "--ply", ply, "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto elements = nlohmann::json::parse(run.out)["elements"].get<std::vector<int>>();
  const Model model = load_model(dataset("pawn-312.off"));
  const Mesh mesh = read_coloured_ply(ply);
  int chosen = 0, sampled = 0;
  for (int e = 0; e < model.element_count(); ++e) {
    const report::Rgb colour = face_colour(mesh, e);
    const bool is_chosen = std::count(elements.begin(), elements.end(), e) > 0;
    EXPECT_EQ(colour == report::kChosenColour, is_chosen) << e;
    chosen += colour == report::kChosenColour;
    sampled += colour == report::kSampledColour;
  }
  EXPECT_EQ(chosen, 7);
  EXPECT_EQ(chosen + sampled, 40);  // one walk of 40 visits, each a different triangle
}

TEST(PicturesCli, EvaluateDrawsTheGivenSet) {
  const std::string dir = temp_dir();
  ASSERT_EQ(run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--svg",
                     dir + "/square.svg"}).status, 0);
  const XmlElement root = parse_xml(read_text(dir + "/square.svg"));
  EXPECT_TRUE(contains(all_text(root), "square.xy: m = 4, mu = 0.5, Q1 = ")) << all_text(root);
  EXPECT_NE(find_id(root, "contact-4"), nullptr);
  ASSERT_EQ(run_cli({"evaluate", dataset("cube.off"), "--elements", "0,3,5,7,9,11", "--ply", dir + "/cube.ply"}).status, 0);
  const Mesh mesh = read_coloured_ply(dir + "/cube.ply");
  EXPECT_EQ(face_colour(mesh, 3), report::kChosenColour);
  EXPECT_EQ(face_colour(mesh, 4), report::kOtherColour);
}

// Issue 22.3: every file search and evaluate write is named on standard error, as refine and
// sweep name theirs, and standard output keeps the JSON alone.
TEST(PicturesCli, EveryWrittenFileIsNamedOnStandardError) {
  const std::string dir = temp_dir();
  const auto run = run_cli({"search", dataset("pawn-312.off"), "--points", "6", "--starts", "closest", "--max-visited",
                            "20", "--ply", dir + "/pawn.ply", "--distance-map", dir + "/map.ply", "--contacts-out",
                            dir + "/chosen.csv", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const int start = nlohmann::json::parse(run.out)["start_element"].get<int>();
  EXPECT_EQ(run.err, "wrote " + dir + "/chosen.csv: 6 contacts as x,y,z,nx,ny,nz\n"
                     "wrote " + dir + "/pawn.ply: a PLY picture of the result (6 contacts on 312 triangles)\n"
                     "wrote " + dir + "/map.ply: the distance map from element " + std::to_string(start) +
                     " (euclidean distance, extended neighborhood)\n");
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"chosen.csv", "map.ply", "pawn.ply"}));

  const auto flat = run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--mu", "0.5", "--svg",
                             dir + "/square.svg", "--contacts-out", dir + "/square.csv"});
  ASSERT_EQ(flat.status, 0) << flat.err;
  EXPECT_EQ(flat.err, "wrote " + dir + "/square.csv: 4 contacts as x,y,nx,ny\n"
                      "wrote " + dir + "/square.svg: an SVG picture of the result (4 contacts on 4 segments)\n");
  EXPECT_FALSE(contains(flat.out, "wrote")) << flat.out;
}

// Issue 22.3: a picture's file is named for its format; --ply x.png is refused naming the flag,
// before anything is written (uppercase extensions are the same format).
TEST(PicturesCli, APictureNamedForAnotherFormatIsRefused) {
  const std::string dir = temp_dir();
  for (const auto& [args, line] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"search", dataset("pawn-312.off"), "--points", "7", "--max-visited", "20", "--ply", dir + "/x.png"},
            "holdfast: --ply " + dir + "/x.png: the picture is a PLY file: name it .ply\n"},
           {{"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--svg", dir + "/x.ply", "--contacts-out",
             dir + "/x.csv"},
            "holdfast: --svg " + dir + "/x.ply: the picture is an SVG file: name it .svg\n"}}) {
    const auto run = run_cli(args);
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_EQ(run.err, line);
    EXPECT_TRUE(run.out.empty()) << run.out;
  }
  EXPECT_TRUE(list_dir(dir).empty());
  const auto upper = run_cli({"evaluate", dataset("cube.off"), "--elements", "0,3,5", "--ply", dir + "/CUBE.PLY"});
  EXPECT_EQ(upper.status, 0) << upper.err;
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"CUBE.PLY"});
}

TEST(PicturesCli, WrongDimensionIsRefusedAndLeavesNoFile) {
  const std::string dir = temp_dir();
  struct Case {
    std::vector<std::string> args;
    std::string part;
  };
  const std::vector<Case> cases{
      {{"search", dataset("lshape.xy"), "--points", "3", "--ply", dir + "/x.ply"}, "--ply"},
      {{"search", dataset("pawn-312.off"), "--points", "7", "--svg", dir + "/x.svg"}, "--svg"},
      {{"evaluate", dataset("cube.off"), "--elements", "0,3,5", "--svg", dir + "/x.svg"}, "3D"},
      {{"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--ply", dir + "/x.ply"}, "2D"},
      {{"info", dataset("square.xy"), "--distance-map", dir + "/x.ply", "--from", "0"}, ".svg"},
      {{"info", dataset("cube.off"), "--distance-map", dir + "/x.svg", "--from", "0"}, ".ply"},
      {{"info", dataset("cube.off"), "--distance-map", dir + "/x.ply", "--from", "12"}, "out of range"},
      {{"info", dataset("cube.off"), "--distance-map", dir + "/x.ply"}, "--from"},
      {{"info", dataset("cube.off"), "--from", "3"}, "--distance-map"},
      {{"info", dataset("cube.off"), "--distance-map", dir + "/x.ply", "--from", "1", "--neighborhood", "wide"},
       "--neighborhood"},
  };
  for (const auto& c : cases) {
    const auto run = run_cli(c.args);
    EXPECT_EQ(run.status, 2) << c.args[0] << " " << c.part << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(contains(run.err, c.part)) << run.err;
  }
  EXPECT_TRUE(list_dir(dir).empty());
}

TEST(PicturesCli, AFailedWriteLeavesNoFile) {
  const std::string dir = temp_dir();
  std::filesystem::create_directory(dir + "/taken.svg");  // a folder where the picture should go
  const auto run = run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--svg", dir + "/taken.svg"});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_TRUE(contains(run.err, "taken.svg")) << run.err;
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"taken.svg"});
  const auto missing = run_cli({"evaluate", dataset("square.xy"), "--elements", "0,1,2,3", "--svg", dir + "/no/such.svg"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(contains(missing.err, "no/such.svg")) << missing.err;
}

TEST(PicturesCli, InfoDrawsADistanceMap) {
  const std::string dir = temp_dir();
  const auto run = run_cli({"info", dataset("pawn-312.off"), "--distance-map", dir + "/map.ply", "--from", "40",
                            "--neighborhood", "standard", "--distance", "discrete", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["elements"], 312);
  EXPECT_EQ(json["distance_map"]["from"], 40);
  EXPECT_EQ(json["distance_map"]["neighborhood"], "standard");
  const Model model = load_model(dataset("pawn-312.off"));
  const auto steps = edge_neighbour_steps(model, 40);
  EXPECT_EQ(json["distance_map"]["largest_distance"], *std::max_element(steps.begin(), steps.end()));
  EXPECT_EQ(read_coloured_ply(dir + "/map.ply").n_faces(), 312u);

  const auto flat = run_cli({"info", dataset("ellipse-2x1-400.xy"), "--distance-map", dir + "/map.svg", "--from", "0"});
  ASSERT_EQ(flat.status, 0) << flat.err;
  EXPECT_TRUE(contains(flat.out, "distance map")) << flat.out;
  expect_svg_root(parse_xml(read_text(dir + "/map.svg")));
}

// search and evaluate take --distance-map too: from the search's start element by default (the
// search's own neighbourhood and distance), from --from when given.
TEST(PicturesCli, SearchAndEvaluateDrawADistanceMap) {
  const std::string dir = temp_dir();
  const auto run = run_cli({"search", dataset("pawn-312.off"), "--points", "6", "--starts", "closest", "--max-visited",
                            "20", "--neighborhood", "standard", "--distance", "discrete", "--distance-map",
                            dir + "/map.ply", "--json"});
  ASSERT_EQ(run.status, 0) << run.err;
  const int start = nlohmann::json::parse(run.out)["start_element"].get<int>();
  const Model model = load_model(dataset("pawn-312.off"));
  const Mesh mesh = read_coloured_ply(dir + "/map.ply");
  std::vector<report::Rgb> colours;
  for (int e = 0; e < model.element_count(); ++e) colours.push_back(face_colour(mesh, e));
  EXPECT_EQ(colours[static_cast<std::size_t>(start)], report::kSourceColour);
  expect_colours_follow(edge_neighbour_steps(model, start), colours, start);

  ASSERT_EQ(run_cli({"evaluate", dataset("square.xy"), "--elements", "2,0,1", "--distance-map", dir + "/a.svg"}).status, 0);
  const XmlElement first = parse_xml(read_text(dir + "/a.svg"));
  EXPECT_EQ(parse_hex(find_id(first, "segment-2")->attributes.at("stroke")), report::kSourceColour);
  ASSERT_EQ(run_cli({"evaluate", dataset("square.xy"), "--elements", "2,0,1", "--distance-map", dir + "/b.svg", "--from",
                     "3"}).status, 0);
  const XmlElement given = parse_xml(read_text(dir + "/b.svg"));
  EXPECT_EQ(parse_hex(find_id(given, "segment-3")->attributes.at("stroke")), report::kSourceColour);

  for (const auto& args : std::vector<std::vector<std::string>>{
           {"search", dataset("square.xy"), "--points", "3", "--distance-map", dir + "/x.ply"},
           {"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--distance-map", dir + "/x.svg", "--from", "9"},
           {"evaluate", dataset("square.xy"), "--elements", "0,1,2", "--from", "1"}}) {
    const auto bad = run_cli(args);
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{"a.svg", "b.svg", "map.ply"}));
}
