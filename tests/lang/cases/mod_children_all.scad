module twice() { children(); children(); }
twice() { echo("a"); echo("b"); }
