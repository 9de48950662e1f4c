//! The syntax tree of a MAC program.

use crate::diag::Pos;

/// Binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `**`
    Pow,
}

/// An expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where it starts (for a binary operation: the operator).
    pub pos: Pos,
}

/// Expression kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An integer literal (digits as written).
    Int(String),
    /// A real literal (as written).
    Real(String),
    /// A scalar variable.
    Var(String),
    /// An array element `A$I` or `A$(I,J)`.
    Elem(String, Vec<Expr>),
    /// A function call `F(x, ...)` (built-in or statement function).
    Call(String, Vec<Expr>),
    /// Unary minus.
    Neg(Box<Expr>),
    /// A binary operation.
    Bin(BinOp, Box<Expr>, Box<Expr>),
}

/// Relations of IF.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rel {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
    /// `=`
    Eq,
    /// `/=`
    Ne,
}

/// The left side of an assignment or an item of READ.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// The variable or array name.
    pub name: String,
    /// Subscripts (empty for a scalar).
    pub subs: Vec<Expr>,
    /// Where the name is.
    pub pos: Pos,
}

/// One assignment `T = e` (or `D X = e` in an INTEGRATE body).
#[derive(Clone, Debug, PartialEq)]
pub struct Assign {
    /// Whether it is a derivative `D X = e`.
    pub derivative: bool,
    /// The target.
    pub target: Target,
    /// The value.
    pub value: Expr,
}

/// An array declaration `A(10)` or `B(3,3)`.
#[derive(Clone, Debug, PartialEq)]
pub struct ArrayDecl {
    /// Name.
    pub name: String,
    /// Dimensions (1 or 2).
    pub dims: Vec<usize>,
    /// Where the name is.
    pub pos: Pos,
}

/// A name with its position.
pub type Named = (String, Pos);

/// Statement kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// One or more assignments separated by commas.
    Assign(Vec<Assign>),
    /// `GO TO n`.
    GoTo(u32, Pos),
    /// `IF a rel b GO TO n`.
    If {
        /// Left side.
        lhs: Expr,
        /// Relation.
        rel: Rel,
        /// Right side.
        rhs: Expr,
        /// Target label and its position.
        target: (u32, Pos),
    },
    /// `FOR I = a TO b [STEP k]`.
    For {
        /// Counter.
        var: Named,
        /// Start.
        from: Expr,
        /// Limit.
        to: Expr,
        /// Constant step (default 1).
        step: i64,
    },
    /// `INTEGRATE T STEP H [STEPS N]: X, Y`.
    Integrate {
        /// The independent variable.
        time: Named,
        /// The step.
        step: Expr,
        /// Number of steps (default one).
        steps: Option<Expr>,
        /// The state variables.
        vars: Vec<Named>,
    },
    /// `END` of FOR, INTEGRATE or SUBROUTINE.
    End,
    /// `READ list`.
    Read(Vec<Target>),
    /// `PUNCH list`.
    Punch(Vec<Expr>),
    /// `PRINT list`.
    Print(Vec<Expr>),
    /// `STOP`.
    Stop,
    /// `CONTINUE` (does nothing; a place for a label).
    Continue,
    /// `INTEGER I, J`.
    Integer(Vec<Named>),
    /// `ARRAY A(10), B(3,3)`.
    Array(Vec<ArrayDecl>),
    /// `DEF F(X, Y) = e`.
    Def {
        /// Function name.
        name: Named,
        /// Parameters.
        params: Vec<Named>,
        /// Body.
        body: Expr,
    },
    /// `SUBROUTINE name`.
    Subroutine(Named),
    /// `RETURN`.
    Return,
    /// `CALL name`.
    Call(Named),
    /// `RESET`: set every Gill accumulator q to zero.
    Reset,
    /// A statement that failed to parse (already reported); `opens` if it began a block.
    Bad {
        /// Whether it was FOR/INTEGRATE/SUBROUTINE (so that its END does not cascade).
        opens: bool,
    },
}

/// A statement with its label.
#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    /// Statement number and its position.
    pub label: Option<(u32, Pos)>,
    /// What it is.
    pub kind: StmtKind,
    /// Position of the statement's first token after the label.
    pub pos: Pos,
    /// The card (M card of a group) and the statement text, for listings.
    pub card: usize,
}

/// A structured program: blocks nest.
#[derive(Clone, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // a tree built once; boxing would only add noise
pub enum Node {
    /// A simple statement.
    Simple(Stmt),
    /// A block statement (FOR, INTEGRATE, SUBROUTINE) with its body; `end` is the END statement.
    Block {
        /// The opening statement.
        head: Stmt,
        /// The statements inside.
        body: Vec<Node>,
        /// The END statement (None if missing; reported).
        end: Option<Stmt>,
    },
}
