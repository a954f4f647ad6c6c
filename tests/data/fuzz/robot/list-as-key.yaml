# Found by fuzz_robot: in a flow map, `[24]` after a comma is a key (a list); every loader read
# keys with yaml-cpp's as<std::string>(), which threw its own exception instead of a LoadError.
format: officebot-robot/1
body: {radius: 10,[24], mass: 0.08}
