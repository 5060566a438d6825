// The restart test model: a soft elastic block pressed and dragged over a J2 plate
// with Coulomb friction. The block's top layer is a rigid body (reference node at its
// centre of mass) pushed along x at a prescribed speed; a load mass on a preloaded
// spring above it presses it down (plus a ramped nodal load); the plate's bottom is
// fixed and its nodes are mass-scaled by 1.5. Small search radius: a contact search
// every few steps. Built the same way every time (the "freshly built model" of a
// restart), including the pre-run penetration scan. refine > 1 divides every element
// (the resource estimate's model of a realistic size).
#pragma once

#include "kernels/contact/contact_interface.hpp"
#include "tests/contact/contact_meshes.hpp"

#include <algorithm>
#include <memory>
#include <vector>

namespace rw::test {

struct RestartModel {
  static constexpr double kLoadMass = 800.0;  // [kg]
  Domain d;
  GridBlock plate, block;
  std::int32_t ref = -1, load = -1;
  std::unique_ptr<ContactInterface> contact;

  explicit RestartModel(int refine = 1) {
    Material soft = elastic("soft", 1000.0, 1e7, 0.3);
    Material plastic = soft;
    plastic.name = "soft J2";
    plastic.model = MaterialModel::kJ2;
    plastic.yield_stress = 1e5, plastic.tangent_modulus = 1e6;
    MeshBuilder mb;
    const int r = refine;
    plate = mb.add("plate", plastic, uniformAxis(-0.3, 0.9, 12 * r), uniformAxis(-0.2, 0.4, 6 * r),
                   uniformAxis(-0.1, 0.0, 2 * r));
    block = mb.add("block", soft, uniformAxis(0.0, 0.2, 4 * r), uniformAxis(0.0, 0.2, 4 * r),
                   uniformAxis(0.0, 0.1, 2 * r));
    ref = mb.addNode({0.1, 0.1, 0.1});
    load = mb.addNode({0.1, 0.1, 0.3});
    mb.build(d);

    VelocityConstraint fix;
    fix.name = "plate bottom";
    fix.nodes = gridNodes(plate, -1, -1, 0);
    d.constraints.push_back(fix);
    RigidBody rb;
    rb.spec.name = "block top";
    rb.spec.reference_node = ref;
    rb.spec.members = gridNodes(block, -1, -1, block.nz);
    rb.spec.place_reference_at_centre_of_mass = true;
    rb.spec.translation[0] = DofMode::kPrescribed;
    rb.spec.velocity = {0.5, 0.0, 0.0};
    rb.spec.initial_velocity = {0.5, 0.0, 0.0};
    d.rigid_bodies.push_back(rb);
    d.point_masses.push_back({load, kLoadMass});
    d.point_masses.push_back({ref, 5.0});
    d.springs.add(load, ref, 1e5, 1e5, 1e5, 2e3, 2e3, 2e3, 0.0, 0.0, kLoadMass * 9.81);
    d.springs.add(gridNodes(plate, plate.nx, plate.ny, plate.nz)[0], kGround, 1e4, 1e4, 1e4, 10.0, 10.0, 10.0);  // a far plate corner
    NodalLoad press;
    press.node = load;
    press.force = {0.0, 0.0, -2000.0};
    press.amplitude = [](double t) { return std::min(1.0, t / 0.02); };
    d.loads.push_back(press);
    d.gravity = {0.0, 0.0, -9.81};

    const ContactSurface a = contactSurfaceFromHexFaces("block", d.blocks, d.nodes, bottomFaces(block));
    const ContactSurface b = contactSurfaceFromHexFaces("plate", d.blocks, d.nodes, topFaces(plate));
    ContactParams p;
    p.friction = 0.3;
    p.search_radius = 0.004;
    contact = std::make_unique<ContactInterface>(d, a, b, p);
    d.addContributor(contact.get());
    d.finalize();
    std::vector<double> scale(d.nodes.count, 1.0);
    for (std::int32_t n : gridNodes(plate, -1, -1, -1)) scale[n] = 1.5;
    d.setMassScale(scale);
    contact->scanPenetration(d.nodes);
  }
};

}  // namespace rw::test
