module leaf() echo($lvl);
module mid() { $lvl = $lvl + 1; leaf(); children(); }
$lvl = 0;
mid() mid() leaf();
