// Control flow after the mask pass: every condition is uniform, so ifs and loops are
// branches; break/continue/fnret/return that remain are uniform jumps. Lighting regions run
// as jit/interp/executor_lighting.cpp runs them: illuminate/solar once, illuminance once per
// light of the group (lower_lights.cpp).
#include "jit/common/lowering.h"

namespace sljit::jit {

using ir::Opcode;

void Lowering::lower_if(const ir::Inst& inst) {
    Label other = ops_.new_label(), done = ops_.new_label();
    ops_.branch_if_none(mask(inst.ops[0]), other);
    lower_region(inst.regions[0]);
    if (!inst.regions[1].empty()) {
        ops_.jump(done);
        ops_.bind(other);
        lower_region(inst.regions[1]);
        ops_.bind(done);
    } else {
        ops_.bind(other);
        ops_.bind(done);
    }
}

// head: cond region; leave when false; count the iteration (a runaway loop ends the run,
// as RunOptions::max_loop_iterations says); body; step: step region; back to head.
void Lowering::lower_loop(const ir::Inst& inst) {
    Label head = ops_.new_label();
    LoopLabels labels{ops_.new_label(), ops_.new_label()};
    Counter iterations = ops_.new_counter();
    ops_.counter_reset(iterations);
    ops_.bind(head);
    cond_ = ir::kNoValue;
    lower_region(inst.regions[0]);
    if (cond_ == ir::kNoValue) return fail("loop without cond");
    ops_.branch_if_none(mask(cond_), labels.end);
    ops_.counter_step(iterations, layout_.loop_limit, loop_limit_);
    uses_loop_limit_ = true;
    loops_.push_back(labels);
    lower_region(inst.regions[1]);
    ops_.bind(labels.step);
    lower_region(inst.regions[2]);
    ops_.jump(head);
    ops_.bind(labels.end);
    loops_.pop_back();
}

// illuminate(from[, axis, angle]): L = Ps - from, lit where L is in the cone; solar(axis,
// angle): L = solar_direction(R, axis, angle); solar(): L = -R; both light every lane. L is
// stored on the region's lanes, and the body runs once with mask.light = the lit lanes of
// the region (executor_lighting.cpp). The lanes lit so far and their L are kept for the
// group (FrameLayout::lit, light_dir).
void Lowering::lower_lighting(const ir::Inst& inst) {
    if (inst.op == Opcode::Illuminance) return lower_illuminance(inst);
    const bool has_region = inst.mask != ir::kNoValue;
    Mask region = has_region ? mask(inst.mask) : entry_mask();
    // No test, and no join after it (which ends the emitter's value numbering), when the
    // entry lanes are known live.
    const bool entry_region = !has_region || regs(inst.mask).is_entry;
    const bool test_region = !entry_region || !program_.entry_lanes_live;
    Label skip;
    if (test_region) {
        skip = ops_.new_label();
        ops_.branch_if_none(region, skip);
    }
    const int32_t lane = layout_.lane_bytes();
    auto reflection = [&] {
        std::vector<Vec> r;
        for (int c = 0; c < 3; ++c) r.push_back(ops_.load(layout_.reflection + c * lane));
        return r;
    };
    std::vector<Vec> light(3);
    if (inst.op == Opcode::Illuminate) {
        for (int c = 0; c < 3; ++c)
            light[size_t(c)] = ops_.binary(BinaryOp::Sub, ops_.load(layout_.surface_point + c * lane), comp(inst.ops[0], c));
    } else if (inst.ops.size() == 2) {
        light = solar_light_direction(reflection(), inst.ops[0], inst.ops[1], region);
    } else {
        std::vector<Vec> r = reflection();
        for (int c = 0; c < 3; ++c) light[size_t(c)] = ops_.unary(UnaryOp::Neg, r[size_t(c)]);
    }
    ir::SlotId l = fn_.find_slot("L");
    if (l != ir::kNoSlot && fn_.slots[l].type == ir::varying(ir::Kind::V3)) {
        // Under the entry mask only the lanes that never run differ: no masked store.
        const bool masked = has_region && !regs(inst.mask).is_entry;
        for (int c = 0; c < 3; ++c) {
            const int32_t at = layout_.slots[l].offset + c * lane;
            if (masked) ops_.store_masked(at, light[size_t(c)], mask(inst.mask));
            else ops_.store(at, light[size_t(c)]);
        }
    }
    Mask lit = region;
    if (inst.op == Opcode::Illuminate && inst.ops.size() == 3)
        lit = ops_.mask_binary(MaskOp::And, in_light_cone(light, inst.ops[1], inst.ops[2]),
                               has_region ? mask(inst.mask) : entry_mask());
    // light_dir is read on lit lanes only: when this is the light's one illuminate or solar,
    // run once (in no loop), no other lane's value needs keeping.
    size_t emissions = 0, loops = 0;
    ir::walk(fn_, [&](const ir::Inst& i) {
        emissions += i.op == Opcode::Illuminate || i.op == Opcode::Solar;
        loops += i.op == Opcode::Loop;
    });
    for (int c = 0; c < 3; ++c) {
        const int32_t at = layout_.light_dir + c * lane;
        if (emissions == 1 && loops == 0) ops_.store(at, light[size_t(c)]);
        else ops_.store_masked(at, light[size_t(c)], lit);
    }
    ops_.store_mask(layout_.lit, ops_.mask_binary(MaskOp::Or, ops_.load_mask(layout_.lit), lit));
    Mask saved = light_mask_;
    light_mask_ = lit;
    lower_region(inst.regions[0]);
    light_mask_ = saved;
    if (test_region) ops_.bind(skip);
}

} // namespace sljit::jit
