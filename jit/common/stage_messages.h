// Message passing between the stages of a group on the JIT, which runs the stages one after
// the other over the whole batch (interp::GroupRunner lets each read the others at any
// time). Each surface(), displacement() or atmosphere() call that asks another stage is
// answered when the group compiles: a parameter the stage's code never writes and whose
// bound value is a constant (a default or an instance setting) is that constant; one of a
// stage that ran before is what it left, written back by its blocks to a hidden batch
// variable that the asking stage copies each block. What neither answers is refused.
#pragma once

#include "jit/common/program.h"
#include "jit/group.h"
#include "sljit/batch.h"

#include <string>
#include <utility>
#include <vector>

namespace sljit::jit {

class StageMessages {
public:
    // Plans the group's messages; `errors` gets one message per call the JIT cannot answer.
    StageMessages(const Group& group, std::vector<std::string>& errors);

    // After layout_frame (and layout_group for a lit stage): the answers to the calls of
    // `program`, the stage of kind program.fn.kind, and of its lights, with frame room for
    // the copies it reads. False with a message when the frame grows too large.
    bool add_answers(ShaderProgram& program, std::string& error) const;
    // After plan_block_io: the parameters `program` writes back for the stages after it.
    void add_exports(ShaderProgram& program) const;

    // The batch variables of one group run: a stage's exported parameters moved to their
    // hidden names after it ran (the batch's own variables of those names put back), all of
    // them removed at the end, so that the batch ends as interp::run_group leaves it. A hidden
    // name ("displacement:Km") is no SL identifier, so no shader reads it; a batch variable
    // the caller gave that name is set aside for the run and put back, so it cannot collide.
    class Run {
    public:
        Run(const StageMessages& messages, Batch& batch);
        ~Run();
        Run(const Run&) = delete;
        Run& operator=(const Run&) = delete;
        void before(ir::ShaderKind stage);
        void after(ir::ShaderKind stage);

    private:
        const StageMessages& messages_;
        Batch& batch_;
        std::vector<std::pair<std::string, Batch::Variable>> saved_;
        std::vector<std::pair<std::string, Batch::Variable>> callers_hidden_; // the caller's own of those names
    };

    // Whether a stage's parameters travel through the batch (else Run has nothing to do).
    bool carries_values() const { return !exports_.empty(); }

private:
    // A parameter a stage writes back under its own name (`output`: it is one anyway) and
    // that Run moves to `variable`.
    struct Export {
        ir::ShaderKind stage;
        std::string param, variable;
        bool output = false;
    };
    struct Asked {
        ir::ShaderKind asker; // a stage, or Light for the group's lights
        StageMessage answer;
        std::string variable; // a staged answer's hidden batch variable
    };

    std::vector<Export> exports_;
    std::vector<Asked> asked_;
};

} // namespace sljit::jit
