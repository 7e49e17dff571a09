// SPDX-License-Identifier: MIT
#pragma once
// The sub-laws a contact law is composed of, by slot and name, as a deck names them
// (`normal: {law: luding, ...}`, `sliding: {law: coulomb, ...}`): the one registry the deck
// reader asks, as LAMMPS's granular pair style composes its normal, tangential, rolling and
// twisting sub-models by name. Each sub-law owns its parameters and typed history (which
// packs itself), its force, its stiffness for the network tangent and its energy; the
// contact kernel (contact_law.h) composes the slots at compile time, so that the innermost
// loop stays inline. A new sub-law is its kernel, its parameter reader here and one entry
// of the registry.
#include <functional>
#include <string>
#include <vector>

#include "base/input.h"
#include "micro/contact/contact_law.h"

namespace fe2dem {

enum class ContactSlot { Normal, Sliding, Rolling, Torsion, Mastic };

/// The deck key of a slot ("normal", "sliding", ...).
const char* slot_key(ContactSlot slot);

struct SubLaw {
  ContactSlot slot;
  std::string name;  ///< the deck's `law:` value
  /// Reads the sub-law's parameters (the rest of the slot's map) into the law.
  std::function<void(InputMap&, ContactLaw&)> read;
};

/// Every registered sub-law; the first of a slot is its default.
const std::vector<SubLaw>& sublaw_registry();

/// Reads a slot's map: its `law` (the slot's default when absent; an unknown name is an
/// error listing the slot's sub-laws) and that sub-law's parameters. The map is finished.
void read_sublaw(ContactSlot slot, InputMap& m, ContactLaw& law);

}  // namespace fe2dem
