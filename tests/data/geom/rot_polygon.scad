rotate_extrude($fn=7) polygon([[1,0],[2,0],[1.5,1]]);
