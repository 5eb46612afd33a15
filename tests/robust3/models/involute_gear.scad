// Involute spur gear pair (the classic "parametric involute gear" pattern).
module_m = 2;
pressure_angle = 20;
$fn = 32;

function polar(r, a) = [r * cos(a), r * sin(a)];
// involute of base circle rb at roll angle t (degrees)
function involute(rb, t) = [rb * (cos(t) + t * PI / 180 * sin(t)),
                            rb * (sin(t) - t * PI / 180 * cos(t))];
function inv_angle(rb, r) = let(t = acos(rb / r)) tan(t) * 180 / PI - t;

module tooth_profile(teeth) {
  rp = module_m * teeth / 2;
  rb = rp * cos(pressure_angle);
  ra = rp + module_m;
  rr = rp - 1.25 * module_m;
  tmax = sqrt(pow(ra / rb, 2) - 1) * 180 / PI;
  half = 90 / teeth + inv_angle(rb, rp);
  steps = 8;
  flank = [for (i = [0 : steps]) involute(rb, tmax * i / steps)];
  pts = concat(
    [polar(max(rr, 0.1), -half)],
    [for (p = flank) let(a = atan2(p[1], p[0]) - half, r = norm(p)) polar(r, a)],
    [for (i = [steps : -1 : 0]) let(p = flank[i], a = half - atan2(p[1], p[0]), r = norm(p)) polar(r, a)],
    [polar(max(rr, 0.1), half)]);
  polygon(pts);
}

module gear(teeth, thickness = 5, bore = 3) {
  rp = module_m * teeth / 2;
  rr = rp - 1.25 * module_m;
  difference() {
    linear_extrude(thickness) union() {
      circle(r = rr + 0.01);
      for (i = [0 : teeth - 1]) rotate(i * 360 / teeth) tooth_profile(teeth);
    }
    translate([0, 0, -1]) cylinder(d = bore, h = thickness + 2);
  }
}

gear(17);
translate([module_m * (17 + 11) / 2, 0, 0]) rotate(180 / 11) gear(11, 5, 2);
