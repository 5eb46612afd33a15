linear_extrude(height=1) polygon([[0,0],[1.00001,0],[0.3,0.7],[0,1]]);
