module a() b();
module b() echo($parent_modules, parent_module(0), parent_module(1), parent_module(2));
a();
b();
