*echo("disabled");
!echo("root");
#echo("highlight");
%echo("background");
