// moorsim: readers of input decks. Every error is an InputError whose what() is "file:line:
// message".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "moorsim/dynamics_options.hpp"
#include "moorsim/model.hpp"
#include "moorsim/statics.hpp"

namespace moorsim {

/// Environment values that decks may leave out (MAP decks carry no depth, gravity or density).
struct ReadOptions {
  std::optional<double> depth;          ///< water depth, m; overrides the deck's
  std::optional<double> gravity;        ///< m/s^2; default 9.80665 unless the deck gives one
  std::optional<double> water_density;  ///< kg/m^3; default 1025 unless the deck gives one
};

/// A deck turned into a validated model and the solver settings it asked for.
struct Deck {
  System system;
  StaticsOptions statics;
  std::string format;  ///< "map", ...
  /// MAP's REF_POSITION: the world point MAP takes vessel moments about, m (zero unless the deck
  /// sets it). moorsim takes them about the vessel reference point (the vessel-frame origin, at the
  /// pose translation t); MAP's moment is moorsim's plus (t - reference_position) x (total force).
  /// Vessel point positions are not shifted by it.
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();
  /// MoorDyn decks: the dynamic settings of the OPTIONS section and the requested output channels.
  DynamicsOptions dynamics;
  std::vector<OutputChannel> outputs;
};

/// Reads a MAP (MAP++) input deck: LINE DICTIONARY, NODE PROPERTIES, LINE PROPERTIES, SOLVER
/// OPTIONS.
Deck read_map_deck(const std::string& path, const ReadOptions& options = {});
/// Parses MAP deck text; `name` stands for the file in messages.
Deck parse_map_deck(std::string_view text, const std::string& name,
                    const ReadOptions& options = {});

/// Reads a MoorDyn deck of any layout (current v2, the older OpenFAST style, the first generation).
Deck read_moordyn_deck(const std::string& path, const ReadOptions& options = {});
/// Parses MoorDyn deck text; `name` stands for the file in messages.
Deck parse_moordyn_deck(std::string_view text, const std::string& name,
                        const ReadOptions& options = {});

/// Reads any supported deck, recognising the format from its content.
Deck read_deck(const std::string& path, const ReadOptions& options = {});

}  // namespace moorsim
