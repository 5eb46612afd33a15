function t(x) = x ? 1 : 0;
echo(t(0), t(1), t(-1), t(0/0), t(""), t("0"), t([]), t([0]), t(undef), t([0:-1]), t(function() 0));
