echo(true > false, false < true, true >= true, false <= false, true < 1);
