// Hand-written activity scripts. Durations are typical segment lengths of the dataset (about
// 20-150 frames at 30 Hz; pouring, opening and cleaning are the long ones).
#include "afford_simulator/activity_scripts.hpp"

#include <stdexcept>

#include "afford_dataset/labels.hpp"

namespace afford::simulator {

namespace {
using M = Motion;
using D = Destination;

Step null_step(double f = 35) { return {"null", M::Null, -1, -1, D::None, f, ""}; }
Step reach(int o, double f = 35) { return {"reaching", M::Reach, o, -1, D::None, f, ""}; }
Step move(int o, D d, int target = -1, double f = 45) { return {"moving", M::Move, o, target, d, f, ""}; }
Step place(int o, int target = -1, double f = 35) { return {"placing", M::Place, o, target, D::None, f, ""}; }

// Pick object o up, carry it to a new spot on the table, put it down.
void relocate(std::vector<Step>& s, int o) {
  s.push_back(reach(o));
  s.push_back(move(o, D::NewSpot));
  s.push_back(place(o));
}

ActivityScript arranging(int variant) {
  static const char* types[] = {"box", "book", "bowl", "cup"};
  ActivityScript a{"arranging_objects", "placing", {types[variant % 4]}, {}};
  if (variant % 2 == 0) a.steps.push_back(null_step(30));
  relocate(a.steps, 0);
  if (variant % 3 == 1) relocate(a.steps, 0);  // some subjects rearrange twice
  a.steps.push_back(null_step(25));
  return a;
}

ActivityScript cleaning(int variant) {
  ActivityScript a{"cleaning_objects", "cleaning", {"microwave", "cloth"}, {}};
  a.steps = {null_step(35), reach(0, 45), {"opening", M::Open, 0, -1, D::None, 100, ""},
             reach(1, 25), move(1, D::IntoTarget, 0, 40),
             {"cleaning", M::Clean, 1, 0, D::None, 150, ""},
             move(1, D::NewSpot, -1, 25), place(1, -1, 20), reach(0, 20),
             {"closing", M::Close, 0, -1, D::None, 55, ""}};
  if (variant % 2) a.steps.push_back(null_step(25));
  return a;
}

ActivityScript having_meal(int variant) {
  ActivityScript a{"having_meal", "eating", {variant % 2 ? "bowl" : "cup"}, {}};
  auto drink = [&] {
    a.steps.push_back(reach(0, 30));
    a.steps.push_back(move(0, D::Mouth, -1, 40));
    a.steps.push_back({"drinking", M::Drink, 0, -1, D::None, 45, ""});
    a.steps.push_back(move(0, D::NewSpot, -1, 30));
    a.steps.push_back(place(0, -1, 28));
  };
  auto eat = [&] {
    a.steps.push_back(reach(-1, 20));  // to the food on the plate: no tracked object
    a.steps.push_back(move(-1, D::Mouth, -1, 40));
    a.steps.push_back({"eating", M::Eat, -1, -1, D::None, 60, ""});
    a.steps.push_back(move(-1, D::Food, -1, 40));
  };
  a.steps.push_back(null_step(25));
  if (variant % 2) { eat(); drink(); eat(); } else { drink(); a.steps.push_back(null_step(15)); eat(); drink(); }
  return a;
}

ActivityScript making_cereal(int variant) {
  ActivityScript a{"making_cereal", "cereal", {"bowl", "box", "milk"}, {}};
  auto pour_from = [&](int o) {
    a.steps.push_back(reach(o, 30));
    a.steps.push_back(move(o, D::AboveTarget, 0, 40));
    a.steps.push_back({"pouring", M::Pour, o, 0, D::None, 60, ""});
    a.steps.push_back(move(o, D::NewSpot, -1, 35));
    a.steps.push_back(place(o, -1, 35));
  };
  if (variant % 2 == 0) {  // bring the bowl first, as most subjects do
    relocate(a.steps, 0);
  } else {
    a.steps.push_back(null_step(30));
  }
  pour_from(1);
  pour_from(2);
  return a;
}

ActivityScript microwaving(int variant) {
  ActivityScript a{"microwaving_food", "microwave", {"microwave", variant % 2 ? "bowl" : "box"}, {}};
  a.steps = {null_step(45), reach(0, 45), {"opening", M::Open, 0, -1, D::None, 130, ""},
             reach(1, 40), move(1, D::IntoTarget, 0, 120), place(1, 0, 65), reach(0, 35),
             {"closing", M::Close, 0, -1, D::None, 80, ""}, null_step(35)};
  return a;
}

ActivityScript picking(int variant) {
  static const char* types[] = {"bowl", "remote", "cup", "box"};
  ActivityScript a{"picking_objects", "bending", {types[variant % 4]}, {}};
  a.steps = {null_step(25), reach(0, 45), move(0, D::Lift, -1, 90)};
  if (variant % 2) a.steps.push_back(null_step(25));
  return a;
}

ActivityScript stacking(int variant) {
  const int n = variant % 2 ? 4 : 3;
  const char* type = variant % 3 == 0 ? "box" : variant % 3 == 1 ? "bowl" : "plate";
  ActivityScript a{"stacking_objects", "stacking", std::vector<std::string>(n, type), {}};
  a.steps.push_back(null_step(55));
  // Object 0 is the base; the others go on top one by one.
  for (int o = 1; o < n; ++o) {
    a.steps.push_back(reach(o, 38));
    a.steps.push_back(move(o, D::OntoStack, 0, 55));
    a.steps.push_back(place(o, -1, 45));
  }
  return a;
}

ActivityScript taking_food(int variant) {
  ActivityScript a{"taking_food", "takeout", {"microwave", variant % 2 ? "bowl" : "cup"}, {}};
  Step reach_food = reach(1, 45);
  reach_food.target = 0;
  reach_food.target_affordance = "containable";
  a.steps = {null_step(30), reach(0, 55), {"opening", M::Open, 0, -1, D::None, 90, ""},
             reach_food, move(1, D::NewSpot, -1, 65), place(1, -1, 30), reach(0, 20),
             {"closing", M::Close, 0, -1, D::None, 65, ""}};
  return a;
}

ActivityScript taking_medicine(int variant) {
  ActivityScript a{"taking_medicine", "medicine", {"medcinebox", "cup"}, {}};
  if (variant % 2) a.steps.push_back(null_step(25));
  a.steps.push_back(reach(0, 40));
  a.steps.push_back({"opening", M::Open, 0, -1, D::None, 90, ""});
  a.steps.push_back(reach(0, 15));
  a.steps.push_back(move(-1, D::Mouth, -1, 45));  // the pill to the mouth
  a.steps.push_back({"eating", M::Eat, -1, -1, D::None, 20, ""});
  a.steps.push_back(reach(1, 35));
  a.steps.push_back(move(1, D::Mouth, -1, 30));
  a.steps.push_back({"drinking", M::Drink, 1, -1, D::None, 55, ""});
  a.steps.push_back(move(1, D::NewSpot, -1, 20));
  a.steps.push_back(place(1, -1, 50));
  return a;
}

ActivityScript unstacking(int variant) {
  const int n = variant % 2 ? 4 : 3;
  const char* type = variant % 3 == 0 ? "plate" : variant % 3 == 1 ? "bowl" : "box";
  ActivityScript a{"unstacking_objects", "unstacking", std::vector<std::string>(n, type), {}};
  a.steps.push_back(null_step(48));
  // Objects start stacked, object n-1 on top; take them off from the top down.
  for (int o = n - 1; o >= 1; --o) relocate(a.steps, o);
  a.steps.push_back(null_step(40));
  return a;
}
}  // namespace

ActivityScript activity_script(int activity, int variant) {
  if (activity < 0 || activity >= dataset::kNumActivities)
    throw std::invalid_argument("activity index must be 0..9, got " + std::to_string(activity));
  const std::string_view name = dataset::kActivityNames[activity];
  if (name == "arranging_objects") return arranging(variant);
  if (name == "cleaning_objects") return cleaning(variant);
  if (name == "having_meal") return having_meal(variant);
  if (name == "making_cereal") return making_cereal(variant);
  if (name == "microwaving_food") return microwaving(variant);
  if (name == "picking_objects") return picking(variant);
  if (name == "stacking_objects") return stacking(variant);
  if (name == "taking_food") return taking_food(variant);
  if (name == "taking_medicine") return taking_medicine(variant);
  if (name == "unstacking_objects") return unstacking(variant);
  throw std::invalid_argument("no script for activity " + std::string(name));
}

int activity_by_name(std::string_view name) {
  const auto i = dataset::activity_index(name);
  if (!i) throw std::invalid_argument("unknown activity '" + std::string(name) + "'");
  return *i;
}

std::vector<std::string> step_affordances(const Step& s, std::size_t n) {
  std::vector<std::string> aff(n, "stationary");
  auto set = [&](int o, const char* a) { if (o >= 0 && static_cast<std::size_t>(o) < n) aff[o] = a; };
  switch (s.motion) {
    case Motion::Null: case Motion::Eat: break;
    case Motion::Reach: set(s.object, "reachable"); break;
    case Motion::Move: set(s.object, "movable"); break;
    case Motion::Pour: set(s.object, "pourable"); set(s.target, "pourto"); break;
    case Motion::Place: set(s.object, "placeable"); set(s.target, "containable"); break;
    case Motion::Open: set(s.object, "openable"); break;
    case Motion::Close: set(s.object, "closeable"); break;
    case Motion::Drink: set(s.object, "drinkable"); break;
    case Motion::Clean: set(s.object, "cleaner"); set(s.target, "cleanable"); break;
  }
  if (!s.target_affordance.empty() && s.target >= 0 && static_cast<std::size_t>(s.target) < n)
    aff[s.target] = s.target_affordance;
  return aff;
}

}  // namespace afford::simulator
