echo(round("2"), floor([1.5]), ceil(), round(1, 2));
