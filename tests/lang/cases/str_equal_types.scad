echo("1" == 1, "true" == true, "" == [], "" == undef, "a" == ["a"]);
