// Helper: defines a value the including file overrides.
ov = "from lib";
function get_ov() = ov;
