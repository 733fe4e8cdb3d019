#pragma once
// Front-view render of a DEM snapshot (thesis §3.4: DEM frames rendered to mimic camera frames):
// spheres as discs coloured by species, drawn in painter's order (farthest first), optional shading
// that darkens the disc edge by scaling RGB (hue and saturation unchanged, so the Table 3.2 classes
// still hold). Pixel (px, py) covers [lo + px/ppm, lo + (px+1)/ppm) horizontally, row 0 at the top.
#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "denseBed/analysis/readers/Image.h"
#include "denseBed/analysis/readers/LiggghtsDump.h"

namespace denseBed::analysis::dia {

using Rgb = std::array<std::uint8_t, 3>;

struct RenderOptions {
    double pixelsPerMetre = 4000.0;    // 4000: 6 pixels across a 1.5 mm particle (Table 3.1)
    int horizontalAxis = 0, verticalAxis = 2;  // the third axis is the depth; the viewer is at its low side
    bool viewerAtLowDepth = true;
    bool boundsFromBox = true;         // image covers the box, or [hLo, hHi] x [vLo, vHi]
    double hLo = 0.0, hHi = 0.0, vLo = 0.0, vHi = 0.0;
    std::map<int, Rgb> colours;        // by type; empty: 1 green, 2 blue, 3 red
    Rgb background{20, 20, 20};        // S = 0: bed background for Table 3.2
    bool shading = true;
};

// Needs radius; throws AnalysisError on a type without a colour.
readers::Image renderSnapshot(const readers::ParticleSnapshot& snapshot, const RenderOptions& options);

// "green", "blue", "red" (pure colours the Table 3.2 classes accept) or "r,g,b" (0-255).
Rgb colourFromName(const std::string& name);

}  // namespace denseBed::analysis::dia
