// Self-intersecting polygon (bowtie) extruded: the two lobes touch at one point.
linear_extrude(3) polygon([[0, 0], [10, 10], [10, 0], [0, 10]]);
