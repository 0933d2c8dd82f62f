// Builder: appends instructions, infers result types and tracks the open constructs.
#include "frontend/ir/builder.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace sljit::ir {

namespace {
enum FrameKind { kRoot, kIf, kLoop, kFnBlock, kLighting };
} // namespace

// One open construct (or the root). `region` is where code goes; after a terminator the
// frame is dead and code goes to `sink`, which is dropped when the region closes.
struct Builder::Frame {
    int kind = kRoot;
    Inst* construct = nullptr; // the If/Loop/... instruction in the parent region
    Region* region = nullptr;  // nullptr for the root: resolved by region()
    int stage = 0;             // If: 0 then, 1 else; Loop: 0 cond, 1 body, 2 step
    bool dead = false;
    std::unique_ptr<Region> sink;
};

Builder::Builder(Function& fn) : Builder(fn, fn.body) {}

Builder::Builder(Function& fn, Region& into) : Builder(fn, into, value_types(fn)) {}

Builder::Builder(Function& fn, Region& into, std::vector<Type> types)
    : fn_(fn), root_(&into), types_(std::move(types)) {
    known_ = types_.size();
    frames_.push_back(std::make_unique<Frame>());
}

Builder::~Builder() = default;

void Builder::fail(const char* what) const {
    std::fprintf(stderr, "sljit::ir::Builder misuse: %s\n", what);
    std::abort();
}

Type Builder::type_of(ValueId v) const {
    if (v >= known_) fail("operand is not a value of this function");
    return types_[v];
}

void Builder::note_type(ValueId v, Type t) {
    // Values come one at a time: grow by doubling, not by one each.
    if (v >= types_.size()) types_.resize(std::max<size_t>(v + 1, 2 * types_.size()));
    known_ = std::max<size_t>(known_, v + 1);
    types_[v] = t;
}

Region& Builder::region() {
    Frame& f = *frames_.back();
    if (f.dead) return *f.sink;
    if (f.region) return *f.region;
    if (init_slot_ != kNoSlot) return fn_.slots[init_slot_].init;
    return *root_;
}

bool Builder::any_varying(std::span<const ValueId> ops) const {
    for (ValueId v : ops)
        if (type_of(v).varying) return true;
    return false;
}

ValueId Builder::append(Inst&& inst) {
    std::vector<Inst>& insts = region().insts;
    if (insts.capacity() == 0) insts.reserve(4);
    insts.push_back(std::move(inst)); // `inst` may live in this region: push_back allows it
    return placed(insts.back());
}

Inst& Builder::place() {
    std::vector<Inst>& insts = region().insts;
    // Regions of a few instructions are the common case: start there rather than grow
    // (and move every instruction) at one, two and four.
    if (insts.capacity() == 0) insts.reserve(4);
    return insts.emplace_back();
}

ValueId Builder::placed(const Inst& inst) {
    if (inst.has_result()) note_type(inst.result, inst.type);
    for (ValueId v : inst.ops) type_of(v); // checks that operands exist
    Frame& f = *frames_.back();
    if (inst.info().terminator && !f.dead) {
        f.dead = true;
        f.sink = std::make_unique<Region>();
    }
    return inst.result;
}

ValueId Builder::emit(Opcode op, Type type, OperandList ops, int32_t imm) {
    Inst& i = place();
    i.op = op;
    i.type = type;
    i.imm = imm;
    i.ops = std::move(ops);
    if (!type.is_void()) i.result = fn_.new_value();
    return placed(i);
}

// ----- slots

SlotId Builder::param(std::string_view name, Type t, bool output) {
    Slot s;
    s.name = name;
    s.kind = SlotKind::Param;
    s.type = t;
    s.output = output;
    return fn_.add_slot(std::move(s));
}

SlotId Builder::global(std::string_view name, Type t, bool readonly) {
    Slot s;
    s.name = name;
    s.kind = SlotKind::Global;
    s.type = t;
    s.readonly = readonly;
    return fn_.add_slot(std::move(s));
}

// Function::unique_slot_name's answer (base, base.1, base.2, ...: the first free), without
// trying again the names this builder already handed out. Most names are free the first
// time (a shader's own variables): only a base that needed a suffix is remembered.
std::string Builder::unique_slot_name(std::string_view base) {
    auto it = last_suffix_.find(base);
    if (it == last_suffix_.end()) {
        if (!may_be_taken(base) || fn_.find_slot(base) == kNoSlot) return std::string(base);
        it = last_suffix_.emplace(std::string(base), 0).first;
    }
    int n = it->second + 1;
    std::string name = std::string(base) + "." + std::to_string(n);
    for (; may_be_taken(name) && fn_.find_slot(name) != kNoSlot; ++n)
        name = std::string(base) + "." + std::to_string(n + 1);
    it->second = n;
    return name;
}

namespace {
size_t name_bit(std::string_view name) {
    if (name.empty()) return 0;
    auto c = [](char ch) { return static_cast<size_t>(static_cast<unsigned char>(ch)); };
    return (name.size() * 131 + c(name.front()) * 7 + c(name.back())) % 1024;
}
} // namespace

bool Builder::may_be_taken(std::string_view slot_name) {
    for (; filtered_slots_ < fn_.slots.size(); ++filtered_slots_)
        taken_names_.set(name_bit(fn_.slots[filtered_slots_].name));
    return taken_names_.test(name_bit(slot_name));
}

void Builder::rename_slot(SlotId s, std::string name) {
    if (s >= fn_.slots.size()) fail("rename_slot: no such slot");
    fn_.slots[s].name = std::move(name);
    taken_names_.set(name_bit(fn_.slots[s].name));
}

SlotId Builder::local(std::string_view name, Type t) {
    Slot s;
    s.name = unique_slot_name(name);
    s.kind = SlotKind::Local;
    s.type = t;
    return fn_.add_slot(std::move(s));
}

SlotId Builder::mask_slot(std::string_view name) {
    Slot s;
    s.name = unique_slot_name(name);
    s.kind = SlotKind::Mask;
    s.type = varying(Kind::B);
    return fn_.add_slot(std::move(s));
}

void Builder::begin_param_init(SlotId p) {
    if (p >= fn_.slots.size() || fn_.slots[p].kind != SlotKind::Param)
        fail("begin_param_init: not a parameter");
    if (frames_.size() != 1 || init_slot_ != kNoSlot || frames_.back()->dead)
        fail("begin_param_init inside a construct or another initializer");
    init_slot_ = p;
}

void Builder::end_param_init() {
    if (init_slot_ == kNoSlot || frames_.size() != 1) fail("end_param_init without begin");
    Frame& f = *frames_.back();
    f.dead = false;
    f.sink.reset();
    init_slot_ = kNoSlot;
}

// ----- constants

ValueId Builder::constant_f(float x) {
    Inst& i = place();
    i.op = Opcode::Const;
    i.type = uniform(Kind::F32);
    i.fimm = {x};
    i.result = fn_.new_value();
    return placed(i);
}

ValueId Builder::constant_v3(float x, float y, float z) {
    Inst& i = place();
    i.op = Opcode::Const;
    i.type = uniform(Kind::V3);
    i.fimm = {x, y, z};
    i.result = fn_.new_value();
    return placed(i);
}

ValueId Builder::constant_m44(const std::array<float, 16>& m) {
    Inst& i = place();
    i.op = Opcode::Const;
    i.type = uniform(Kind::M44);
    i.fimm.assign(m.begin(), m.end());
    i.result = fn_.new_value();
    return placed(i);
}

ValueId Builder::constant_str(std::string_view s) {
    std::string text(s); // before place(): `s` may point into the region's instructions
    Inst& i = place();
    i.op = Opcode::Const;
    i.type = uniform(Kind::Str);
    i.name = std::move(text);
    i.result = fn_.new_value();
    return placed(i);
}

ValueId Builder::constant_b(bool b) {
    Inst& i = place();
    i.op = Opcode::Const;
    i.type = uniform(Kind::B);
    i.imm = b ? 1 : 0;
    i.result = fn_.new_value();
    return placed(i);
}

// ----- storage

ValueId Builder::load(SlotId s) {
    if (s >= fn_.slots.size()) fail("load: no such slot");
    Inst& i = place();
    i.op = Opcode::Load;
    i.type = fn_.slots[s].type.element();
    i.slot = s;
    i.result = fn_.new_value();
    return placed(i);
}

void Builder::store(SlotId s, ValueId v, ValueId mask) {
    if (s >= fn_.slots.size()) fail("store: no such slot");
    Inst& i = place();
    i.op = Opcode::Store;
    i.slot = s;
    i.ops = {v};
    i.mask = mask;
    placed(i);
}

ValueId Builder::load_elem(SlotId s, ValueId index) {
    if (s >= fn_.slots.size()) fail("load_elem: no such slot");
    Inst& i = place();
    i.op = Opcode::LoadElem;
    Type t = fn_.slots[s].type.element();
    t.varying = t.varying || type_of(index).varying;
    i.type = t;
    i.slot = s;
    i.ops = {index};
    i.result = fn_.new_value();
    return placed(i);
}

void Builder::store_elem(SlotId s, ValueId index, ValueId v, ValueId mask) {
    if (s >= fn_.slots.size()) fail("store_elem: no such slot");
    Inst& i = place();
    i.op = Opcode::StoreElem;
    i.slot = s;
    i.ops = {index, v};
    i.mask = mask;
    placed(i);
}

// ----- arithmetic

ValueId Builder::emit_arith(Opcode op, ValueId a, ValueId b) {
    Kind ka = type_of(a).kind, kb = type_of(b).kind;
    if (ka == Kind::V3 && kb == Kind::F32) b = splat(b);
    if (ka == Kind::F32 && kb == Kind::V3) a = splat(a);
    Type t = type_of(a);
    t.varying = t.varying || type_of(b).varying;
    return emit(op, t, {a, b});
}

ValueId Builder::fadd(ValueId a, ValueId b) { return emit_arith(Opcode::FAdd, a, b); }
ValueId Builder::fsub(ValueId a, ValueId b) { return emit_arith(Opcode::FSub, a, b); }
ValueId Builder::fmul(ValueId a, ValueId b) { return emit_arith(Opcode::FMul, a, b); }
ValueId Builder::fdiv(ValueId a, ValueId b) { return emit_arith(Opcode::FDiv, a, b); }
ValueId Builder::fmin(ValueId a, ValueId b) { return emit_arith(Opcode::FMin, a, b); }
ValueId Builder::fmax(ValueId a, ValueId b) { return emit_arith(Opcode::FMax, a, b); }
ValueId Builder::fneg(ValueId a) { return emit(Opcode::FNeg, type_of(a), {a}); }

ValueId Builder::fma(ValueId a, ValueId b, ValueId c) {
    Type t = type_of(a);
    if (t.kind == Kind::F32 && type_of(b).kind == Kind::V3) t = type_of(b);
    if (t.kind == Kind::F32 && type_of(c).kind == Kind::V3) t = type_of(c);
    if (t.kind == Kind::V3) {
        if (type_of(a).kind == Kind::F32) a = splat(a);
        if (type_of(b).kind == Kind::F32) b = splat(b);
        if (type_of(c).kind == Kind::F32) c = splat(c);
    }
    ValueId ops[] = {a, b, c};
    t.varying = any_varying(ops);
    return emit(Opcode::Fma, t, {a, b, c});
}

ValueId Builder::op(Opcode o, std::initializer_list<ValueId> operands, int32_t imm) {
    std::span<const ValueId> ops(operands.begin(), operands.size());
    if (!op_info(o).pure || o == Opcode::Const || is_call(o)) fail("op: not a pure operator");
    bool v = any_varying(ops);
    Type t;
    switch (o) {
    case Opcode::Dot:
    case Opcode::Extract:
    case Opcode::MComp:
    case Opcode::B2F: t = uniform(Kind::F32); break;
    case Opcode::Cross:
    case Opcode::Insert:
    case Opcode::Make3:
    case Opcode::Splat: t = uniform(Kind::V3); break;
    case Opcode::MMul:
    case Opcode::MInsert: t = uniform(Kind::M44); break;
    case Opcode::And:
    case Opcode::Or:
    case Opcode::Not: t = uniform(Kind::B); break;
    case Opcode::MaskEntry:
    case Opcode::MaskLight:
    case Opcode::MaskAnd:
    case Opcode::MaskAndNot:
    case Opcode::MaskOr:
    case Opcode::MaskNot: t = uniform(Kind::B); v = true; break;
    case Opcode::Any:
    case Opcode::All: t = uniform(Kind::B); v = false; break;
    case Opcode::Select: t = ops.size() > 1 ? type_of(ops[1]) : kVoid; break;
    case Opcode::Blend: t = ops.size() > 1 ? type_of(ops[1]) : kVoid; v = true; break;
    default:
        if (is_fcmp(o)) {
            t = uniform(Kind::B);
        } else {
            if (ops.empty()) fail("op: operator needs operands");
            t = type_of(ops[0]);
        }
        break;
    }
    t.varying = v;
    return emit(o, t, OperandList(ops.begin(), ops.end()), imm);
}

ValueId Builder::dot(ValueId a, ValueId b) { return op(Opcode::Dot, {a, b}); }
ValueId Builder::cross(ValueId a, ValueId b) { return op(Opcode::Cross, {a, b}); }
ValueId Builder::extract(ValueId v, int k) { return op(Opcode::Extract, {v}, k); }
ValueId Builder::insert(ValueId v, ValueId x, int k) { return op(Opcode::Insert, {v, x}, k); }
ValueId Builder::make3(ValueId x, ValueId y, ValueId z) { return op(Opcode::Make3, {x, y, z}); }
ValueId Builder::splat(ValueId x) { return op(Opcode::Splat, {x}); }
ValueId Builder::mmul(ValueId a, ValueId b) { return op(Opcode::MMul, {a, b}); }
ValueId Builder::mcomp(ValueId m, int row, int col) {
    return op(Opcode::MComp, {m}, row * 4 + col);
}
ValueId Builder::minsert(ValueId m, ValueId x, int row, int col) {
    return op(Opcode::MInsert, {m, x}, row * 4 + col);
}
ValueId Builder::fcmp(Opcode o, ValueId a, ValueId b) {
    if (!is_fcmp(o)) fail("fcmp: not a comparison opcode");
    Kind ka = type_of(a).kind, kb = type_of(b).kind;
    if (ka == Kind::V3 && kb == Kind::F32) b = splat(b);
    if (ka == Kind::F32 && kb == Kind::V3) a = splat(a);
    return op(o, {a, b});
}
ValueId Builder::logic_and(ValueId a, ValueId b) { return op(Opcode::And, {a, b}); }
ValueId Builder::logic_or(ValueId a, ValueId b) { return op(Opcode::Or, {a, b}); }
ValueId Builder::logic_not(ValueId a) { return op(Opcode::Not, {a}); }
ValueId Builder::select(ValueId c, ValueId a, ValueId b) {
    Kind ka = type_of(a).kind, kb = type_of(b).kind;
    if (ka == Kind::V3 && kb == Kind::F32) b = splat(b);
    if (ka == Kind::F32 && kb == Kind::V3) a = splat(a);
    return op(Opcode::Select, {c, a, b});
}
ValueId Builder::b2f(ValueId c) { return op(Opcode::B2F, {c}); }

// ----- calls

ValueId Builder::call(Type type, std::string_view callee, std::span<const CallArg> args) {
    std::string name(callee); // before place(): `callee` may point into the region
    Inst& i = place();
    i.op = Opcode::Call;
    i.name = std::move(name);
    if (type.varying) i.imm = kCallVarying;
    bool v = type.varying;
    for (size_t k = 0; k < args.size(); ++k) {
        const CallArg& a = args[k];
        if (a.value != kNoValue) {
            v = v || type_of(a.value).varying;
            i.ops.push_back(a.value);
        } else {
            if (a.slot >= fn_.slots.size()) fail("call: no such slot argument");
            if (!a.out) v = v || fn_.slots[a.slot].type.varying;
            i.slot_args.push_back(SlotArg{static_cast<uint32_t>(k), a.slot, a.out});
        }
    }
    if (!type.is_void()) {
        i.type = type.with_varying(v);
        i.type.count = 0;
        i.result = fn_.new_value();
    }
    return placed(i);
}

ValueId Builder::call_se(Type type, std::string_view callee, std::span<const CallArg> args,
                         ValueId mask) {
    ValueId r = call(type, callee, args);
    Inst& i = region().insts.back();
    i.op = Opcode::CallSe;
    i.mask = mask;
    return r;
}

// ----- masks

ValueId Builder::mask_entry() { return op(Opcode::MaskEntry, {}); }
ValueId Builder::mask_light() { return op(Opcode::MaskLight, {}); }
ValueId Builder::mask_and(ValueId a, ValueId b) { return op(Opcode::MaskAnd, {a, b}); }
ValueId Builder::mask_andnot(ValueId a, ValueId b) { return op(Opcode::MaskAndNot, {a, b}); }
ValueId Builder::mask_or(ValueId a, ValueId b) { return op(Opcode::MaskOr, {a, b}); }
ValueId Builder::mask_not(ValueId a) { return op(Opcode::MaskNot, {a}); }
ValueId Builder::any(ValueId m) { return op(Opcode::Any, {m}); }
ValueId Builder::all(ValueId m) { return op(Opcode::All, {m}); }
ValueId Builder::blend(ValueId m, ValueId n, ValueId o) { return op(Opcode::Blend, {m, n, o}); }

// ----- control flow

Inst& Builder::open_construct(Inst&& inst, int region_index, int kind) {
    inst.regions.resize(op_info(inst.op).regions);
    append(std::move(inst));
    Inst& c = region().insts.back();
    auto f = std::make_unique<Frame>();
    f->kind = kind;
    f->construct = &c;
    f->region = &c.regions[region_index];
    frames_.push_back(std::move(f));
    return c;
}

void Builder::close(int kind) {
    if (frames_.size() < 2 || frames_.back()->kind != kind) fail("end of a construct not open");
    frames_.pop_back();
}

void Builder::begin_if(ValueId cond) {
    Inst i;
    i.op = Opcode::If;
    i.ops = {cond};
    type_of(cond);
    open_construct(std::move(i), 0, kIf);
}

void Builder::begin_else() {
    Frame& f = *frames_.back();
    if (f.kind != kIf || f.stage != 0) fail("begin_else outside the then side of an if");
    f.stage = 1;
    f.region = &f.construct->regions[1];
    f.dead = false;
    f.sink.reset();
}

void Builder::end_if() { close(kIf); }

void Builder::begin_loop() {
    Inst i;
    i.op = Opcode::Loop;
    open_construct(std::move(i), 0, kLoop);
}

void Builder::begin_loop_body(ValueId cond) {
    Frame& f = *frames_.back();
    if (f.kind != kLoop || f.stage != 0) fail("begin_loop_body outside a loop's condition");
    if (!f.dead) {
        Inst c;
        c.op = Opcode::Cond;
        c.ops = {cond};
        append(std::move(c));
    }
    f.stage = 1;
    f.region = &f.construct->regions[1];
    f.dead = false;
    f.sink.reset();
}

void Builder::begin_loop_step() {
    Frame& f = *frames_.back();
    if (f.kind != kLoop || f.stage != 1) fail("begin_loop_step outside a loop's body");
    f.stage = 2;
    f.region = &f.construct->regions[2];
    f.dead = false;
    f.sink.reset();
}

void Builder::end_loop() {
    if (frames_.back()->kind == kLoop && frames_.back()->stage == 0)
        fail("end_loop before begin_loop_body");
    close(kLoop);
}

void Builder::break_loop(int depth) {
    Inst i;
    i.op = Opcode::Break;
    i.imm = depth;
    append(std::move(i));
}

void Builder::continue_loop(int depth) {
    Inst i;
    i.op = Opcode::Continue;
    i.imm = depth;
    append(std::move(i));
}

void Builder::begin_fnblock() {
    Inst i;
    i.op = Opcode::FnBlock;
    open_construct(std::move(i), 0, kFnBlock);
}

void Builder::end_fnblock() { close(kFnBlock); }

void Builder::fnret() {
    Inst i;
    i.op = Opcode::FnRet;
    append(std::move(i));
}

void Builder::return_shader() {
    Inst i;
    i.op = Opcode::Return;
    append(std::move(i));
}

void Builder::begin_illuminance(ValueId position, ValueId axis, ValueId angle, ValueId category) {
    if ((axis == kNoValue) != (angle == kNoValue)) fail("illuminance: axis without angle");
    Inst i;
    i.op = Opcode::Illuminance;
    if (category != kNoValue) i.ops.push_back(category);
    i.ops.push_back(position);
    if (axis != kNoValue) i.ops.insert(i.ops.end(), {axis, angle});
    open_construct(std::move(i), 0, kLighting);
}

void Builder::begin_illuminate(ValueId from, ValueId axis, ValueId angle) {
    if ((axis == kNoValue) != (angle == kNoValue)) fail("illuminate: axis without angle");
    Inst i;
    i.op = Opcode::Illuminate;
    i.ops.push_back(from);
    if (axis != kNoValue) i.ops.insert(i.ops.end(), {axis, angle});
    open_construct(std::move(i), 0, kLighting);
}

void Builder::begin_solar(ValueId axis, ValueId angle) {
    if ((axis == kNoValue) != (angle == kNoValue)) fail("solar: axis without angle");
    Inst i;
    i.op = Opcode::Solar;
    if (axis != kNoValue) i.ops = {axis, angle};
    open_construct(std::move(i), 0, kLighting);
}

void Builder::end_lighting() { close(kLighting); }

int Builder::loop_depth() const {
    int n = 0;
    for (auto it = frames_.rbegin(); it != frames_.rend(); ++it) {
        if ((*it)->kind == kFnBlock || (*it)->kind == kLighting) break;
        if ((*it)->kind == kLoop && (*it)->stage > 0) ++n;
    }
    return n;
}

bool Builder::in_fnblock() const {
    for (const auto& f : frames_)
        if (f->kind == kFnBlock) return true;
    return false;
}

bool Builder::unreachable() const { return frames_.back()->dead; }

} // namespace sljit::ir
