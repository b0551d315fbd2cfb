// Figure composition: rendered views laid out in one labelled image, as the
// paper's multi-panel figures are (an overview across the top, close-ups
// below), and the labels themselves.
//
// Units: pixels. Ownership: value types. Invariants: panelLayout's cells do
// not overlap and fit its figure size; composePanels needs one image per
// cell, of the cell's size (std::invalid_argument otherwise).
#pragma once

#include <string>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/render_scene.h"

namespace vine::render {

struct PanelCell {
  int x = 0, y = 0;  // top-left [px]
  int w = 0, h = 0;  // [px]
};

struct PanelLayout {
  int width_px = 0;
  int height_px = 0;
  std::vector<PanelCell> cells;  // in panel order
};

// `count` panels of cell_w x cell_h in rows of `columns`, gap_px apart and
// around. With wide_first, the first panel spans the whole top row at
// width / wide_aspect height (an overview of a long course); the others
// follow in rows below.
PanelLayout panelLayout(std::size_t count, int cell_w, int cell_h, int columns, bool wide_first,
                        double wide_aspect = 3.0, int gap_px = 6);

// Draws each image into its cell over a white background and labels it
// with its text (drawLabel).
Image composePanels(const PanelLayout& layout, const std::vector<Image>& images, const std::vector<std::string>& labels);

// A label at the image's top-left: dark box, white text, the glyph scale
// growing with the image height (2 below 720 px, then 1 per 360 px).
void drawLabel(Image& image, const std::string& text);

// Panel letters: 0 -> "(a)", 25 -> "(z)", 26 -> "(aa)".
std::string panelLetter(std::size_t index);

}  // namespace vine::render
