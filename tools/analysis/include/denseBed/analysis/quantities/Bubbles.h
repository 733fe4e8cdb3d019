#pragma once
// Bubbles in a void-fraction field on a 2D rectilinear grid (models.md §5.4, thesis Ch4):
//  * bubble = connected component (4-neighbour) of cells with eps > contour (default eps_b = 0.8);
//  * its boundary = the eps_b contour by linear interpolation between cell centres (marching squares,
//    saddles resolved as separate); the domain walls close the contour at the wall faces;
//  * area A enclosed by the contour (Green's theorem), D_eq = sqrt(4A/pi) (L7195-7197), centroid;
//  * <dP/dn>_BS: contour-length average of grad P . n (outward normal), grad P by central differences;
//  * detachment: the time at which the contour of the bubble stops touching the orifice cells.
#include <cstddef>
#include <optional>
#include <vector>

#include "denseBed/analysis/readers/FoamField.h"

namespace denseBed::analysis::quantities {

struct BubbleOptions {
    double contour = 0.8;                    // eps_b
    std::vector<std::size_t> orificeCells;   // grid indices i + nx*j
};

struct Bubble {
    std::size_t cells = 0;
    double cellArea = 0.0;            // sum of the areas of the cells with eps > contour [m^2]
    double area = 0.0;                // enclosed by the interpolated contour [m^2]
    double equivalentDiameter = 0.0;  // sqrt(4 A / pi) [m]
    double centroidX = 0.0, centroidY = 0.0;
    double perimeter = 0.0;           // contour length [m] (wall faces included)
    double meanNormalPressureGradient = 0.0;  // <dP/dn>_BS [Pa/m]; NaN without a pressure field
    bool touchesOrifice = false;      // holds an orifice cell
};

struct BubbleField {
    std::vector<int> label;           // per grid cell: bubble index, or -1
    std::vector<Bubble> bubbles;
};

// eps and pressure (optional, may be null) in grid order, grid.size() values each.
BubbleField detectBubbles(const readers::Grid2D& grid, const std::vector<double>& eps, const BubbleOptions& options,
                          const std::vector<double>* pressure = nullptr);

// D_eq = sqrt(4A/pi) (thesis L7195-7197).
double equivalentDiameter(double area);

// Bottom-row cells whose centre lies in [xBegin, xEnd].
std::vector<std::size_t> orificeCells(const readers::Grid2D& grid, double xBegin, double xEnd);

struct Detachment {
    double time = 0.0;          // first frame in which the tracked bubble no longer touches the orifice
    double previousTime = 0.0;  // last frame in which it did (detachment lies in between)
    Bubble bubble;              // the bubble at `time`
};

// Follows the bubble at the orifice through successive frames: the successor of the attached bubble
// is the bubble of the next frame that overlaps it most.
class DetachmentTracker {
public:
    // Returns the detachment when this frame shows one.
    std::optional<Detachment> add(double time, const BubbleField& frame);
    const std::vector<Detachment>& detachments() const { return events_; }

private:
    std::vector<char> attached_;
    bool haveAttached_ = false;
    double lastTime_ = 0.0;
    std::vector<Detachment> events_;
};

}  // namespace denseBed::analysis::quantities
