linear_extrude(1) offset(delta=-0.5, chamfer=true) polygon([[0,0],[6,0],[6,4],[3,6],[0,4]]);
