// Helper: warnings raised inside an included file report this file's name.
function lib_bad() = lib_missing_var + 1;
module lib_bad_module() lib_missing_module();
