echo(true, false, !true, !false, !!1, !0, true == 1, false == 0);
