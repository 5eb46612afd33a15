offset(delta=0.5) polygon([[0,0],[4,0],[2,1],[4,3],[0,3]]);
