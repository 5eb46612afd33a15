echo($fn, $fa, $fs, $t, $vpt, $vpr, $vpd, $vpf);
