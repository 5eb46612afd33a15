// sphere($fn=2000) has 2e6 vertices, beyond kMaxPrimitiveVertices (its projection ran for
// minutes).
projection() sphere(10, $fn=2000);
