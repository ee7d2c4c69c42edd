// `robocop edges`: the tutorial's edge detector on an image.
#include <cstdio>
#include <memory>
#include <string>

#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "common/errors.h"
#include "vision/edges.h"
#include "vision/image_io.h"

namespace robocop::cli {

void add_edges_command(CLI::App& root, int& exit_code) {
  struct Args {
    std::string image, out, hood = "ring8";
    int threshold = 40;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand(
      "edges",
      "The tutorial's edge detector: a pixel is an edge (white) when the lightest and the darkest\n"
      "of its 8 neighbours differ by more than the threshold; colour images are made grey first.\n"
      "Try several thresholds, as the tutorial says, to find the one that shows the outlines.\n"
      "  robocop edges frame.png --threshold 40 --out edges.png\n"
      "  robocop edges frame.png --neighbourhood square3x3 --out grad.png   (= 3x3 morphological gradient)");
  cmd->add_option("image", args->image, "Image (8-bit grey or BGR)")->required();
  cmd->add_option("--threshold", args->threshold, "Edge when max - min > this, 0..254")->capture_default_str();
  cmd->add_option("--out", args->out, "Binary edge image to write (PNG)")->required();
  cmd->add_option("--neighbourhood", args->hood, "ring8 (the tutorial's 8 neighbours) or square3x3 (with the pixel)")
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    if (args->threshold < 0 || args->threshold > 254)
      throw InputError("edges: --threshold " + std::to_string(args->threshold) + " is out of range (expected 0..254)");
    if (args->hood != "ring8" && args->hood != "square3x3")
      throw InputError("edges: --neighbourhood '" + args->hood + "' is not known (expected ring8 or square3x3)");
    const cv::Mat img = vision::load_grey_or_bgr_image(args->image);
    cv::Mat grey, edges;
    if (img.channels() == 3) cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    else grey = img;
    vision::detect_edges(grey, args->threshold, edges,
                         args->hood == "ring8" ? vision::EdgeNeighbourhood::Ring8 : vision::EdgeNeighbourhood::Square3x3);
    vision::save_image(edges, args->out);
    std::printf("wrote %s: %dx%d, %d edge pixels (%.1f %%) at threshold %d\n", args->out.c_str(), edges.cols, edges.rows,
                cv::countNonZero(edges), 100.0 * cv::countNonZero(edges) / (static_cast<double>(edges.total())),
                args->threshold);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_edges_command);

}  // namespace robocop::cli
