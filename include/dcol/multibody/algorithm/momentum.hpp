// Whole-system quantities of a floating-base tree in the inertial frame: the centre of mass, the
// momentum (linear, and angular about the inertial origin or about the centre of mass) and the
// kinetic energy, summed over the bodies. They read forward_kinematics with velocities, which
// these functions run first; q of size nq, v of size nv.
#pragma once

#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::multibody {

template <class T>
Vector3<T> center_of_mass(const Model& model, Data<T>& data, const ConstVectorRef<T>& q) {
  forward_kinematics(model, data, q);
  Vector3<T> sum = Vector3<T>::Zero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Inertiad& inertia = model.body(i).inertia;
    sum += data.placement[i].act(Vector3<T>(inertia.lever.template cast<T>())) * inertia.mass;
  }
  return Vector3<T>(sum * (1.0 / model.total_mass()));
}

// The spatial momentum about the inertial origin, in inertial axes: linear momentum and angular
// momentum about the origin.
template <class T>
Force<T> momentum(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                  const ConstVectorRef<T>& v) {
  forward_kinematics(model, data, q, v);
  Force<T> sum;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Force<T> local = model.body(i).inertia.template cast<T>() * data.velocity[i];
    sum += data.placement[i].act(local);
  }
  return sum;
}

// The angular momentum about the system's centre of mass, in inertial axes.
template <class T>
Vector3<T> angular_momentum_about_com(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                                      const ConstVectorRef<T>& v) {
  const Vector3<T> com = center_of_mass(model, data, q);
  const Force<T> h = momentum(model, data, q, v);
  return Vector3<T>(h.angular - cross(com, h.linear));
}

template <class T>
T kinetic_energy(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                 const ConstVectorRef<T>& v) {
  forward_kinematics(model, data, q, v);
  T energy(0.0);
  for (int i = 0; i < model.num_bodies(); ++i) {
    energy += model.body(i).inertia.template cast<T>().kinetic_energy(data.velocity[i]);
  }
  return energy;
}

}  // namespace dcol::multibody
