# Found by fuzz_tasks: `? ` starts an explicit key, here a list of one command.
format: officebot-tasks/1
tasks:
? - {id: 1, departure: 1, destination: 2, deadline: 1}
