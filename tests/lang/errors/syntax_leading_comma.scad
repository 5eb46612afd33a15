echo([,,3]);
