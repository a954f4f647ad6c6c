#pragma once
/// \file What each fuzz target does with one input: hands the bytes to a loader as its file's
/// content (docs/reliability.md, "Fuzzing"). Shared by the libFuzzer targets (fuzz_<name>) and the
/// replay test of the crashes they found (tests/data/fuzz/<name>/, fuzz_replay_test.cpp).
///
/// Each function returns when the loader accepts the input and throws officebot::LoadError when
/// it refuses it. Anything else (another exception, a crash, a leak, undefined behaviour, a hang,
/// a loaded model that breaks its own invariants) is a finding.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace officebot::fuzz {

/// An office YAML (parse_office), its mesh found among the shipped ones (assets/office/).
void office(std::string_view bytes);
/// A mesh file given to the office loader's mesh half (load_mesh_parts, through assimp): named
/// .glb when it starts with glTF's binary magic, .gltf when it starts with '{', .obj otherwise,
/// in a scratch folder that also holds the shipped office.mtl.
void mesh(std::string_view bytes);
/// A robot file (parse_robot).
void robot(std::string_view bytes);
/// A behaviour-network file, by its `kind`: a module set (the default), a module, a propositions
/// or a primitives file; the files it names are found among the shipped ones (assets/networks/).
void modules(std::string_view bytes);
/// A planner file, by its `format`: planner settings (officebot-planner), otherwise a behaviour
/// library.
void library(std::string_view bytes);
/// A task file, and its timeline as the planner receives it.
void tasks(std::string_view bytes);
/// An experiment file, through load_plan, written as experiments/paper/<file> of a scratch copy of
/// experiments/ beside the shipped assets/ (so that the shipped files' relative paths resolve).
void experiment(std::string_view bytes);

using Target = void (*)(std::string_view);
/// Every target by name (the name of its fuzzer, fuzz_<name>, and of its folder of cases).
const std::map<std::string, Target>& targets();

/// The repository (shipped assets and experiments are read from there, never written).
std::filesystem::path source_dir();

}  // namespace officebot::fuzz
