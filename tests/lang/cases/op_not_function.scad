f = function() 0;
echo(!f, f ? "t" : "f", !!f);
