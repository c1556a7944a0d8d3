package org.shadeweaver.host;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;

/**
 * A GLSL expression of the small pure subset the host can compute (space-free paper, section 2.3:
 * work on uniforms alone runs once per model, on the CPU): float literals, names, unary minus, the
 * four arithmetic operators, swizzles, vector constructors and the componentwise built-in
 * functions. The parser also reads the rest of GLSL's expression grammar (comparisons, logic, the
 * conditional operator, indexing, calls of any function) so that a statement of an atom body can be
 * searched for host-computable parts; {@link #hostComputable} says which nodes those are. The same
 * class prints a node with other names, gives its GLSL type, and evaluates it in double precision,
 * which is how the renderer computes a derived uniform from the scene.
 *
 * @param root the parsed expression
 * @param text the source text the offsets of its nodes point into
 */
public record HostExpression(Node root, String text) {

  /** A node of the expression, with the character offsets of its first and past its last token. */
  public sealed interface Node permits Name, Literal, Unary, Binary, Call, Member, Other {
    /** {@return the offset of the node's first character in the source text} */
    int start();

    /** {@return the offset just past the node's last character} */
    int end();
  }

  /**
   * A variable.
   *
   * @param name its identifier
   * @param start offset of its first character
   * @param end offset past its last character
   */
  public record Name(String name, int start, int end) implements Node {}

  /**
   * A number as written.
   *
   * @param spelling the literal's text
   * @param isFloat true for a floating-point literal, false for an integer
   * @param start offset of its first character
   * @param end offset past its last character
   */
  public record Literal(String spelling, boolean isFloat, int start, int end) implements Node {}

  /**
   * A prefix operator: {@code -}, {@code +} or {@code !}.
   *
   * @param op the operator
   * @param operand what it applies to
   * @param start offset of the operator
   * @param end offset past the operand
   */
  public record Unary(String op, Node operand, int start, int end) implements Node {}

  /**
   * A binary operator, arithmetic, comparison or logic.
   *
   * @param op the operator
   * @param left its left operand
   * @param right its right operand
   * @param start offset of the left operand
   * @param end offset past the right operand
   */
  public record Binary(String op, Node left, Node right, int start, int end) implements Node {}

  /**
   * A call of a function or constructor by name.
   *
   * @param function the called name
   * @param args the arguments
   * @param start offset of the name
   * @param end offset past the closing parenthesis
   */
  public record Call(String function, List<Node> args, int start, int end) implements Node {
    /**
     * Copies the arguments.
     *
     * @param function the called name
     * @param args the arguments
     * @param start offset of the name
     * @param end offset past the closing parenthesis
     */
    public Call {
      args = List.copyOf(args);
    }
  }

  /**
   * A swizzle or field: {@code v.xyz}.
   *
   * @param base the vector
   * @param field the letters after the dot
   * @param start offset of the base
   * @param end offset past the field
   */
  public record Member(Node base, String field, int start, int end) implements Node {}

  /**
   * Something the host never computes (the conditional operator, indexing): its parts are kept so
   * that a host-computable part inside can still be found.
   *
   * @param parts the sub-expressions
   * @param start offset of its first character
   * @param end offset past its last character
   */
  public record Other(List<Node> parts, int start, int end) implements Node {
    /**
     * Copies the parts.
     *
     * @param parts the sub-expressions
     * @param start offset of its first character
     * @param end offset past its last character
     */
    public Other {
      parts = List.copyOf(parts);
    }
  }

  /** Componentwise functions of one argument: the result has the argument's type. */
  private static final Set<String> UNARY_FUNCTIONS =
      Set.of(
          "abs",
          "sign",
          "floor",
          "ceil",
          "fract",
          "sqrt",
          "inversesqrt",
          "exp",
          "log",
          "exp2",
          "log2",
          "sin",
          "cos",
          "tan",
          "asin",
          "acos",
          "radians",
          "degrees",
          "normalize");

  /** Componentwise functions of several arguments, typed by the argument at the index given. */
  private static final Map<String, Integer> GENERIC_FUNCTIONS =
      Map.of(
          "max", 0, "min", 0, "pow", 0, "mod", 0, "clamp", 0, "mix", 0, "step", 1, "smoothstep", 2);

  /** Functions with a fixed result: the float-valued geometric ones and cross. */
  private static final Set<String> GEOMETRIC_FUNCTIONS =
      Set.of("dot", "length", "distance", "cross");

  /**
   * Parses one expression, the whole of {@code text} from {@code from} to {@code to}.
   *
   * @param text the source text
   * @param from offset where the expression starts
   * @param to offset where it ends
   * @return the expression, or null when the text is not a single expression this parser reads
   */
  public static HostExpression parse(String text, int from, int to) {
    List<Token> tokens = Token.lex(text, from, to);
    if (tokens == null || tokens.isEmpty()) return null;
    Parser p = new Parser(tokens);
    Node root = p.conditional();
    if (root == null || p.at < tokens.size()) return null;
    return new HostExpression(root, text);
  }

  /**
   * Parses a whole string as one expression.
   *
   * @param text the expression
   * @return it parsed, or null when it is not an expression this parser reads
   */
  public static HostExpression parse(String text) {
    return parse(text, 0, text.length());
  }

  /**
   * True when the host can compute {@code node}: every name is one of {@code model} (values that
   * are the same for the whole model), every operation is arithmetic, a swizzle, a constructor or a
   * built-in function of {@link HostExpression}'s list, and every literal is a float (an integer
   * only as a constructor's argument).
   *
   * @param node a node of a parsed expression
   * @param model the names of model-frequency values
   * @return whether the host can evaluate it
   */
  public static boolean hostComputable(Node node, Set<String> model) {
    return computable(node, model, false);
  }

  private static boolean computable(Node node, Set<String> model, boolean inConstructor) {
    if (node instanceof Name n) return model.contains(n.name());
    if (node instanceof Literal l) return l.isFloat() || inConstructor;
    if (node instanceof Unary u) return u.op().equals("-") && computable(u.operand(), model, false);
    if (node instanceof Binary b) {
      return b.op().length() == 1
          && "+-*/".contains(b.op())
          && computable(b.left(), model, false)
          && computable(b.right(), model, false);
    }
    if (node instanceof Call c) {
      if (!isKnownFunction(c.function()) || c.args().isEmpty()) return false;
      boolean constructor = isConstructor(c.function());
      for (Node a : c.args()) if (!computable(a, model, constructor)) return false;
      return true;
    }
    if (node instanceof Member m) return isSwizzle(m.field()) && computable(m.base(), model, false);
    return false;
  }

  /**
   * True when the node does work worth moving: an operator or a built-in function somewhere in it
   * (a constructor or swizzle of names alone costs the GPU nothing).
   *
   * @param node a node
   * @return whether it computes something
   */
  public static boolean computes(Node node) {
    if (node instanceof Name || node instanceof Literal) return false;
    if (node instanceof Member m) return computes(m.base());
    if (node instanceof Call c && isConstructor(c.function())) {
      for (Node a : c.args()) if (computes(a)) return true;
      return false;
    }
    return true;
  }

  /**
   * The names a node reads, in first-appearance order.
   *
   * @param node a node
   * @return its variables
   */
  public static List<String> names(Node node) {
    List<String> out = new ArrayList<>();
    collectNames(node, out);
    return out;
  }

  private static void collectNames(Node node, List<String> out) {
    if (node instanceof Name n) {
      if (!out.contains(n.name())) out.add(n.name());
    }
    for (Node child : children(node)) collectNames(child, out);
  }

  /**
   * The direct sub-expressions of a node, left to right.
   *
   * @param node a node
   * @return its operands, arguments or parts
   */
  public static List<Node> children(Node node) {
    if (node instanceof Unary u) return List.of(u.operand());
    if (node instanceof Binary b) return List.of(b.left(), b.right());
    if (node instanceof Call c) return c.args();
    if (node instanceof Member m) return List.of(m.base());
    if (node instanceof Other o) return o.parts();
    return List.of();
  }

  /**
   * Prints a host-computable node in canonical spacing with its names renamed: {@code diffuseColor
   * * lightColor}. Parentheses are written where the tree needs them.
   *
   * @param node a host-computable node
   * @param rename the new name of each name (names not in it are kept)
   * @return GLSL text
   */
  public static String print(Node node, Map<String, String> rename) {
    StringBuilder out = new StringBuilder();
    print(node, rename, 0, out);
    return out.toString();
  }

  private static void print(Node node, Map<String, String> rename, int outer, StringBuilder out) {
    if (node instanceof Name n) {
      out.append(rename.getOrDefault(n.name(), n.name()));
    } else if (node instanceof Literal l) {
      out.append(l.spelling());
    } else if (node instanceof Unary u) {
      out.append(u.op());
      print(u.operand(), rename, 3, out);
    } else if (node instanceof Binary b) {
      int level = b.op().equals("+") || b.op().equals("-") ? 1 : 2;
      if (level < outer) out.append('(');
      print(b.left(), rename, level, out);
      out.append(' ').append(b.op()).append(' ');
      // The right operand binds tighter: a - (b - c), a / (b * c).
      print(b.right(), rename, level + 1, out);
      if (level < outer) out.append(')');
    } else if (node instanceof Call c) {
      out.append(c.function()).append('(');
      for (int i = 0; i < c.args().size(); i++) {
        if (i > 0) out.append(", ");
        print(c.args().get(i), rename, 0, out);
      }
      out.append(')');
    } else if (node instanceof Member m) {
      print(m.base(), rename, 4, out);
      out.append('.').append(m.field());
    } else {
      throw new IllegalArgumentException("not host-computable: " + node);
    }
  }

  /**
   * The GLSL type of a host-computable node, given its names' types.
   *
   * @param node a host-computable node
   * @param types each name's GLSL type ({@code float}, {@code vec2}, {@code vec3}, {@code vec4})
   * @return {@code float} or {@code vecN}, or null when the types do not fit together
   */
  public static String type(Node node, Function<String, String> types) {
    int n = size(node, types);
    return n <= 0 ? null : n == 1 ? "float" : "vec" + n;
  }

  /** The component count of a node's value, or 0 when it is not a float scalar or vector. */
  private static int size(Node node, Function<String, String> types) {
    if (node instanceof Name n) return sizeOf(types.apply(n.name()));
    if (node instanceof Literal) return 1;
    if (node instanceof Unary u) return size(u.operand(), types);
    if (node instanceof Binary b) return broadcast(size(b.left(), types), size(b.right(), types));
    if (node instanceof Call c) return callSize(c, types);
    if (node instanceof Member m) {
      int base = size(m.base(), types);
      return base >= 2 && swizzleFits(m.field(), base) ? m.field().length() : 0;
    }
    return 0;
  }

  private static int callSize(Call c, Function<String, String> types) {
    List<Node> args = c.args();
    int[] sizes = new int[args.size()];
    for (int i = 0; i < sizes.length; i++) {
      sizes[i] = size(args.get(i), types);
      if (sizes[i] == 0) return 0;
    }
    String f = c.function();
    if (f.equals("float")) return sizes.length == 1 && sizes[0] == 1 ? 1 : 0;
    if (isConstructor(f)) {
      int want = f.charAt(3) - '0';
      if (sizes.length == 1) return sizes[0] == 1 || sizes[0] >= want ? want : 0;
      int total = 0;
      for (int s : sizes) total += s;
      return total == want ? want : 0;
    }
    if (UNARY_FUNCTIONS.contains(f)) return sizes.length == 1 ? sizes[0] : 0;
    Integer typed = GENERIC_FUNCTIONS.get(f);
    if (typed != null) {
      int arity = f.equals("clamp") || f.equals("mix") || f.equals("smoothstep") ? 3 : 2;
      if (sizes.length != arity) return 0;
      int n = sizes[typed];
      // The other arguments are of the same size or (max, min, mod, clamp, mix, step, smoothstep)
      // a float.
      for (int i = 0; i < arity; i++) {
        if (i == typed || sizes[i] == n) continue;
        if (sizes[i] != 1 || f.equals("pow")) return 0;
      }
      return n;
    }
    return switch (f) {
      case "dot", "distance" -> sizes.length == 2 && sizes[0] == sizes[1] ? 1 : 0;
      case "length" -> sizes.length == 1 ? 1 : 0;
      case "cross" -> sizes.length == 2 && sizes[0] == 3 && sizes[1] == 3 ? 3 : 0;
      default -> 0;
    };
  }

  private static int broadcast(int a, int b) {
    if (a == 0 || b == 0) return 0;
    if (a == b || b == 1) return a;
    return a == 1 ? b : 0;
  }

  private static int sizeOf(String glslType) {
    if (glslType == null) return 0;
    return switch (glslType) {
      case "float" -> 1;
      case "vec2" -> 2;
      case "vec3" -> 3;
      case "vec4" -> 4;
      default -> 0;
    };
  }

  /**
   * Evaluates a host-computable node in double precision, as GLSL would componentwise.
   *
   * @param node a host-computable node whose names {@code values} knows
   * @param values each name's value, its components in order
   * @return the value's components
   * @throws IllegalArgumentException when a name has no value or the node is not host-computable
   */
  public static double[] evaluate(Node node, Function<String, double[]> values) {
    if (node instanceof Name n) {
      double[] v = values.apply(n.name());
      if (v == null) throw new IllegalArgumentException("no value for '" + n.name() + "'");
      return v.clone();
    }
    if (node instanceof Literal l) {
      return new double[] {Double.parseDouble(l.spelling().replaceAll("[fF]$", ""))};
    }
    if (node instanceof Unary u) return map(evaluate(u.operand(), values), x -> -x);
    if (node instanceof Binary b) {
      return arithmetic(b.op(), evaluate(b.left(), values), evaluate(b.right(), values));
    }
    if (node instanceof Call c) return call(c, values);
    if (node instanceof Member m) return swizzle(evaluate(m.base(), values), m.field());
    throw new IllegalArgumentException("not host-computable: " + node);
  }

  private static double[] call(Call c, Function<String, double[]> values) {
    List<double[]> a = new ArrayList<>();
    for (Node arg : c.args()) a.add(evaluate(arg, values));
    String f = c.function();
    if (f.equals("float")) return new double[] {a.get(0)[0]};
    if (isConstructor(f)) {
      int want = f.charAt(3) - '0';
      double[] out = new double[want];
      if (a.size() == 1 && a.get(0).length == 1) {
        java.util.Arrays.fill(out, a.get(0)[0]);
        return out;
      }
      int k = 0;
      for (double[] v : a) for (double x : v) if (k < want) out[k++] = x;
      return out;
    }
    return switch (f) {
      case "abs" -> map(a.get(0), Math::abs);
      case "sign" -> map(a.get(0), Math::signum);
      case "floor" -> map(a.get(0), Math::floor);
      case "ceil" -> map(a.get(0), Math::ceil);
      case "fract" -> map(a.get(0), x -> x - Math.floor(x));
      case "sqrt" -> map(a.get(0), Math::sqrt);
      case "inversesqrt" -> map(a.get(0), x -> 1 / Math.sqrt(x));
      case "exp" -> map(a.get(0), Math::exp);
      case "log" -> map(a.get(0), Math::log);
      case "exp2" -> map(a.get(0), x -> Math.pow(2, x));
      case "log2" -> map(a.get(0), x -> Math.log(x) / Math.log(2));
      case "sin" -> map(a.get(0), Math::sin);
      case "cos" -> map(a.get(0), Math::cos);
      case "tan" -> map(a.get(0), Math::tan);
      case "asin" -> map(a.get(0), Math::asin);
      case "acos" -> map(a.get(0), Math::acos);
      case "radians" -> map(a.get(0), Math::toRadians);
      case "degrees" -> map(a.get(0), Math::toDegrees);
      case "normalize" -> {
        double l = Math.sqrt(dot(a.get(0), a.get(0)));
        yield map(a.get(0), x -> x / l);
      }
      case "max" -> zip(a.get(0), a.get(1), Math::max);
      case "min" -> zip(a.get(0), a.get(1), Math::min);
      case "pow" -> zip(a.get(0), a.get(1), Math::pow);
      case "mod" -> zip(a.get(0), a.get(1), (x, y) -> x - y * Math.floor(x / y));
      case "step" -> zip(a.get(1), a.get(0), (x, e) -> x < e ? 0 : 1);
      case "clamp" -> zip(zip(a.get(0), a.get(1), Math::max), a.get(2), Math::min);
      case "mix" -> zip(a.get(0), a.get(1), a.get(2), (x, y, t) -> x * (1 - t) + y * t);
      case "smoothstep" ->
          zip(
              a.get(0),
              a.get(1),
              a.get(2),
              (lo, hi, x) -> {
                double t = Math.min(Math.max((x - lo) / (hi - lo), 0), 1);
                return t * t * (3 - 2 * t);
              });
      case "dot" -> new double[] {dot(a.get(0), a.get(1))};
      case "length" -> new double[] {Math.sqrt(dot(a.get(0), a.get(0)))};
      case "distance" -> {
        double[] d = zip(a.get(0), a.get(1), (x, y) -> x - y);
        yield new double[] {Math.sqrt(dot(d, d))};
      }
      case "cross" -> {
        double[] x = a.get(0);
        double[] y = a.get(1);
        yield new double[] {
          x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]
        };
      }
      default -> throw new IllegalArgumentException("not a host function: " + f);
    };
  }

  private static double[] arithmetic(String op, double[] x, double[] y) {
    return switch (op) {
      case "+" -> zip(x, y, Double::sum);
      case "-" -> zip(x, y, (p, q) -> p - q);
      case "*" -> zip(x, y, (p, q) -> p * q);
      case "/" -> zip(x, y, (p, q) -> p / q);
      default -> throw new IllegalArgumentException("not host-computable: " + op);
    };
  }

  private static double dot(double[] x, double[] y) {
    double s = 0;
    for (int i = 0; i < x.length; i++) s += x[i] * y[i];
    return s;
  }

  private static double[] map(double[] x, java.util.function.DoubleUnaryOperator f) {
    double[] out = new double[x.length];
    for (int i = 0; i < x.length; i++) out[i] = f.applyAsDouble(x[i]);
    return out;
  }

  /** Componentwise, a scalar operand broadcast to the other's size. */
  private static double[] zip(double[] x, double[] y, java.util.function.DoubleBinaryOperator f) {
    int n = Math.max(x.length, y.length);
    double[] out = new double[n];
    for (int i = 0; i < n; i++) {
      out[i] = f.applyAsDouble(x[x.length == 1 ? 0 : i], y[y.length == 1 ? 0 : i]);
    }
    return out;
  }

  /**
   * A function of three numbers, applied componentwise by {@link #zip(double[], double[], double[],
   * Ternary)}.
   */
  private interface Ternary {
    double apply(double x, double y, double z);
  }

  /** Componentwise over three operands, each scalar broadcast to the largest size. */
  private static double[] zip(double[] x, double[] y, double[] z, Ternary f) {
    int n = Math.max(x.length, Math.max(y.length, z.length));
    double[] out = new double[n];
    for (int i = 0; i < n; i++) {
      out[i] =
          f.apply(x[x.length == 1 ? 0 : i], y[y.length == 1 ? 0 : i], z[z.length == 1 ? 0 : i]);
    }
    return out;
  }

  private static double[] swizzle(double[] v, String field) {
    double[] out = new double[field.length()];
    for (int i = 0; i < out.length; i++) out[i] = v[component(field.charAt(i))];
    return out;
  }

  private static int component(char c) {
    return switch (c) {
      case 'x', 'r', 's' -> 0;
      case 'y', 'g', 't' -> 1;
      case 'z', 'b', 'p' -> 2;
      default -> 3;
    };
  }

  private static boolean isSwizzle(String field) {
    if (field.isEmpty() || field.length() > 4) return false;
    for (String set : List.of("xyzw", "rgba", "stpq")) {
      boolean all = true;
      for (char c : field.toCharArray()) all &= set.indexOf(c) >= 0;
      if (all) return true;
    }
    return false;
  }

  private static boolean swizzleFits(String field, int size) {
    if (!isSwizzle(field)) return false;
    for (char c : field.toCharArray()) if (component(c) >= size) return false;
    return true;
  }

  private static boolean isConstructor(String f) {
    return f.equals("float") || f.equals("vec2") || f.equals("vec3") || f.equals("vec4");
  }

  /**
   * True for a function or constructor the host evaluates (every one is pure: it writes none of its
   * arguments).
   *
   * @param f a function name
   * @return whether {@link #evaluate} knows it
   */
  public static boolean isKnownFunction(String f) {
    return isConstructor(f)
        || UNARY_FUNCTIONS.contains(f)
        || GENERIC_FUNCTIONS.containsKey(f)
        || GEOMETRIC_FUNCTIONS.contains(f);
  }

  /** A token of the expression grammar, with its offsets in the source text. */
  record Token(String text, Type type, int start, int end) {
    enum Type {
      NAME,
      NUMBER,
      OP
    }

    /**
     * The tokens of {@code text[from, to)}, comments skipped; null on a character it cannot read.
     */
    static List<Token> lex(String text, int from, int to) {
      List<Token> out = new ArrayList<>();
      int i = from;
      while (i < to) {
        char c = text.charAt(i);
        if (Character.isWhitespace(c)) {
          i++;
        } else if (c == '/' && i + 1 < to && text.charAt(i + 1) == '/') {
          while (i < to && text.charAt(i) != '\n') i++;
        } else if (c == '/' && i + 1 < to && text.charAt(i + 1) == '*') {
          int close = text.indexOf("*/", i + 2);
          if (close < 0 || close + 2 > to) return null;
          i = close + 2;
        } else if (Character.isLetter(c) || c == '_') {
          int s = i;
          while (i < to && (Character.isLetterOrDigit(text.charAt(i)) || text.charAt(i) == '_'))
            i++;
          out.add(new Token(text.substring(s, i), Type.NAME, s, i));
        } else if (Character.isDigit(c)
            || c == '.' && i + 1 < to && Character.isDigit(text.charAt(i + 1))) {
          int s = i;
          while (i < to
              && (Character.isLetterOrDigit(text.charAt(i))
                  || text.charAt(i) == '.'
                  || (text.charAt(i) == '+' || text.charAt(i) == '-')
                      && (text.charAt(i - 1) == 'e' || text.charAt(i - 1) == 'E')
                      && !text.substring(s, i).startsWith("0x"))) {
            i++;
          }
          String n = text.substring(s, i);
          if (!n.matches(
              "([0-9]+\\.[0-9]*|\\.[0-9]+|[0-9]+)([eE][+-]?[0-9]+)?[fF]?|0[xX][0-9a-fA-F]+[uU]?|[0-9]+[uU]")) {
            return null;
          }
          out.add(new Token(n, Type.NUMBER, s, i));
        } else {
          String two = i + 1 < to ? text.substring(i, i + 2) : "";
          if (Set.of("<=", ">=", "==", "!=", "&&", "||", "^^").contains(two)) {
            out.add(new Token(two, Type.OP, i, i + 2));
            i += 2;
          } else if ("+-*/()<>,.?:![]".indexOf(c) >= 0) {
            out.add(new Token(String.valueOf(c), Type.OP, i, i + 1));
            i++;
          } else {
            return null;
          }
        }
      }
      return out;
    }
  }

  /** Recursive descent over GLSL's precedence levels; null where the tokens do not parse. */
  private static final class Parser {
    private final List<Token> tokens;
    int at;

    Parser(List<Token> tokens) {
      this.tokens = tokens;
    }

    private boolean is(String op) {
      return at < tokens.size()
          && tokens.get(at).type() == Token.Type.OP
          && tokens.get(at).text().equals(op);
    }

    /** Offsets come from the tokens a node spans, so a node's span includes its parentheses. */
    private int startOf(int token) {
      return tokens.get(token).start();
    }

    private int endOfLast() {
      return tokens.get(at - 1).end();
    }

    Node conditional() {
      int first = at;
      Node c = binary(0);
      if (c == null || !is("?")) return c;
      at++;
      Node a = conditional();
      if (a == null || !is(":")) return null;
      at++;
      Node b = conditional();
      return b == null ? null : new Other(List.of(c, a, b), startOf(first), endOfLast());
    }

    private static final List<List<String>> LEVELS =
        List.of(
            List.of("||"),
            List.of("^^"),
            List.of("&&"),
            List.of("==", "!="),
            List.of("<", ">", "<=", ">="),
            List.of("+", "-"),
            List.of("*", "/"));

    Node binary(int level) {
      if (level == LEVELS.size()) return unary();
      int first = at;
      Node left = binary(level + 1);
      while (left != null
          && at < tokens.size()
          && tokens.get(at).type() == Token.Type.OP
          && LEVELS.get(level).contains(tokens.get(at).text())) {
        String op = tokens.get(at++).text();
        Node right = binary(level + 1);
        if (right == null) return null;
        left = new Binary(op, left, right, startOf(first), endOfLast());
      }
      return left;
    }

    Node unary() {
      if (is("-") || is("+") || is("!")) {
        Token op = tokens.get(at++);
        Node operand = unary();
        return operand == null ? null : new Unary(op.text(), operand, op.start(), endOfLast());
      }
      return postfix();
    }

    Node postfix() {
      int first = at;
      Node n = primary();
      while (n != null && (is(".") || is("["))) {
        if (is(".")) {
          at++;
          if (at >= tokens.size() || tokens.get(at).type() != Token.Type.NAME) return null;
          Token f = tokens.get(at++);
          n = new Member(n, f.text(), startOf(first), f.end());
        } else {
          at++;
          Node index = conditional();
          if (index == null || !is("]")) return null;
          at++;
          n = new Other(List.of(n, index), startOf(first), endOfLast());
        }
      }
      return n;
    }

    Node primary() {
      if (at >= tokens.size()) return null;
      Token t = tokens.get(at);
      if (t.type() == Token.Type.NUMBER) {
        at++;
        boolean isFloat = !t.text().matches("[0-9]+[uU]?|0[xX][0-9a-fA-F]+[uU]?");
        return new Literal(t.text(), isFloat, t.start(), t.end());
      }
      if (t.type() == Token.Type.NAME) {
        at++;
        if (!is("(")) return new Name(t.text(), t.start(), t.end());
        at++;
        List<Node> args = new ArrayList<>();
        if (!is(")")) {
          while (true) {
            Node a = conditional();
            if (a == null) return null;
            args.add(a);
            if (is(",")) {
              at++;
              continue;
            }
            break;
          }
        }
        if (!is(")")) return null;
        return new Call(t.text(), args, t.start(), tokens.get(at++).end());
      }
      if (is("(")) {
        at++;
        Node inner = conditional();
        if (inner == null || !is(")")) return null;
        at++;
        return inner;
      }
      return null;
    }
  }
}
