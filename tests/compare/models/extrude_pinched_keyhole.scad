// A hole touching its outer outline at one vertex, and two points meeting at a vertex (a bow,
// 80% too much volume before the caps split such outlines at the touching vertex).
linear_extrude(3, twist = 30, slices = 3)
  polygon([[-1.7705078125, 5.449066162109375], [-5.7294921875, 0], [-1.7705078125, -5.449066162109375],
           [-12.13525390625, -8.8167724609375], [-5.7294921875, 0], [-12.13525390625, 8.8167724609375]]);
