// 4.5e6 vertices: 23 s and 3.2 GB alone under the former kMaxPrimitiveVertices = 5e6, far more
// as the operand of a boolean.
sphere(10, $fn=3000);
