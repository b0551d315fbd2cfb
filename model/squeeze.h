// Squeeze: how an inflated, inextensible thin-membrane tube deforms when it is pushed into a square hole, and the
// contact compliance that represents it on rigid capsule links (Bullet-free; sim/body/rigid_chain applies it).
// Physics (notes 3.5 and 8, [D]; the geometry is exact for a membrane without bending stiffness):
//  * the wall is inextensible, so a squeezed cross-section keeps its perimeter L = 2 pi R;
//  * a pressurised membrane can only curve outward where nothing touches it (free-span curvature P / T > 0), so
//    the squeezed section is convex: in a square channel of side a it is a square with corner arcs of radius r,
//    L = 4 (a - 2 r) + 2 pi r  =>  r = (4 a - L) / (8 - 2 pi), flat contact of width w = a - 2 r on each side;
//  * a flat contact patch transmits the gas pressure, so each side is pressed with P w per unit tube length;
//  * a convex curve inside a square of side a has perimeter <= 4 a, so below a_min = L / 4 = pi R / 2 the tube can
//    only enter by folding inward against the pressure: the indentation per side has a limit
//    delta_max = R - a_min / 2 = R (1 - pi / 4), where the side force reaches P a_min (the fold limit).
// Rigid capsules carry this as linear contact springs whose force at delta_max equals the law's: a secant stiffness
// per unit tube length k' = P a_min / delta_max = P pi / (2 - pi / 2), independent of R, so it scales with P and a
// contact carries k' times the length of tube it stands for (a link's l, shared among its points; the rounded end's
// R, below), never a per-link constant.
// Whether the growing tip gets in is then a force balance at the hole's entry edges: the hemispherical end of a
// capsule of radius R (axial extent R: its sections, each with the same k' whatever their radius, add up to k' R)
// pressed against the four edges of a square hole of side a (indentation delta = R - a / 2)
// meets an axial reaction that peaks before the cap's equator reaches the edge plane; the tip passes if its thrust
// (p pi R^2 minus tail tension) exceeds that peak, and stalls before the hole otherwise.
// Units: SI (m, Pa, N, N/m). No state; pure functions.
#pragma once

namespace vine::model {

// Cross-section of a tube of radius R squeezed symmetrically into a square channel of side a.
struct SquareSection {
  double corner_radius_m = 0.0;  // r of the four corner arcs (R when the round tube fits: no contact)
  double contact_width_m = 0.0;  // flat contact width per side w (0: no contact)
  double area_m2 = 0.0;          // enclosed area (a^2 - (4 - pi) r^2 when squeezed)
  bool fits_without_folds = true;  // a >= a_min
};
SquareSection squareSection(double radius_m, double side_m);

// Smallest square side a_min = pi R / 2 [m] a pressurised tube of radius R enters without folding.
double minimumSquareSide(double radius_m);
// delta_max = R (1 - pi / 4) [m]: indentation per side at the fold limit.
double maximumIndentation(double radius_m);

// Force per unit tube length [N/m] of ONE side when all four sides of a square channel indent the tube by delta
// (side a = 2 (R - delta)): P w. Beyond delta_max the law is not defined (folds): returns P a_min there.
double sideForcePerLength(double pressure_pa, double radius_m, double indentation_m);

// Secant squeeze stiffness per unit tube length [N/m per m of tube] at gauge pressure P: P a_min / delta_max.
double squeezeStiffnessPerLength(double pressure_pa, double radius_m);
// Secant contact stiffness [N/m] of a length l of tube (a capsule link): P a_min l / delta_max.
double linkContactStiffness(double pressure_pa, double radius_m, double link_length_m);
// Secant contact stiffness [N/m] of the tube's hemispherical end: the per-length stiffness over its axial extent R.
double tipEndContactStiffness(double pressure_pa, double radius_m);

// Peak axial reaction [N] on a hemispherical capsule end of radius R, centred on the axis of a square hole of
// side a, from linear contact springs of stiffness k at the four entry edges (one contact per edge, edge at
// lateral distance a / 2): max over the approach distance u of 4 k (R - d) u / d with d = sqrt(u^2 + (a/2)^2).
// 0 when a >= 2 R.
double tipEntryResistance(double stiffness_npm, double radius_m, double side_m);

// Smallest square side [m] whose entry resistance a thrust [N] overcomes (bisection on tipEntryResistance,
// which falls monotonically with a).
double smallestPassableSide(double stiffness_npm, double radius_m, double thrust_n);

}  // namespace vine::model
