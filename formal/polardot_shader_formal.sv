// SPDX-License-Identifier: Apache-2.0
`default_nettype none
// polardot_shader_formal: the formal harness of the shader,
// rtl/polardot_shader.v with its register port (rtl/polardot_shader_regs.v),
// its skid buffers and its tables, for Yosys (read_verilog -formal -sv) and
// ABC; formal/prove_shader.py builds and runs it (docs/verification.md,
// "The shader").
//
// The contract of docs/formats.md ("The shader") is written here a second
// time, as plain Verilog of its text, and no RTL module is instantiated
// for it: the register map (addresses, fields, strobes, reset values,
// responses), when a write takes effect (the frame's configuration is the
// pending set as it stood when its start-of-frame pixel was transferred),
// and the arithmetic per pixel (perturbation, clamps, the specular index,
// lum, colour, rounding, saturation, background).
//
// What is free (formal/prove_shader.py replaces the modules):
//   - the dot-product unit (formal/polardot_shader_dot_free.v): a pure
//     pipeline of 7 steps whose results are free, except that at the
//     tracked pixel's key (its perturbed angles and the frame's L and H),
//     at a clean stage after a good reload, they are the free constants
//     t_nl and t_nh: so the proof holds for every function the unit could
//     compute, and for every value NL and NH can take (C+2 bits);
//   - the tables (formal/polardot_ram_free.v): any contents at time 0; the
//     bump table then never changes, the specular one only by the writes
//     the register port makes.
//
// The technique (as formal/polardot_formal.sv): the environment may tag
// any pixel transferred on s_axis while none is tracked; the tagged pixel
// has the free constant fields t_*; the harness counts the pixels ahead of
// it and records the configuration its frame gets by the contract (t_cfg_q)
// and its specular word (t_spec_q).  The k-th pixel in is the k-th out, and
// every pixel can be the tracked one.
//
// Properties (CHECK = "all": all of them with the stage invariants, for the
// proof; "props": all of them without the invariants, for the mutants;
// "<name>": that one alone; "covers" or "cover_<name>": the covers, each
// asserted never reached, which must FAIL; prove_shader.py reads each
// assertion's output by its label, in the order write_aiger gives them,
// sorted by name):
//   integrity  while the tracked pixel is the oldest inside and m_axis_tvalid
//              is high, m_axis_tdata is the contract's colour of it, and
//              tuser, tlast its own
//   latch      while the tracked pixel is in the pipeline (P0 .. OU), the
//              active set is its frame's configuration and the specular
//              word it reads is the word its frame started with: no write
//              changes a started frame
//   phantom    m_axis_tvalid only while a pixel is inside
//   bounded    no more pixels inside than the shader has places (16)
//   accept     an empty shader out of reset has s_axis_tready high
//   hold       m_axis_t{valid,data,user,last} hold while valid and not ready
//   in_reset   while rst_ni is low: s_axis_tready, m_axis_tvalid, the
//              AXI4-Lite readies and valids low
//   unit_env   the unit's load protocol (the units' headers): at a latch the
//              pipeline holds no pixel; while busy no pixel enters; the
//              active L and H change only in the clock after a latch
//   axil_hold  bvalid, bresp and rvalid, rdata, rresp hold until taken
//   axil_one   a write response only for a request whose address and data
//              both came, and a read response exactly the clock after each
//              read request: one response per request
//   bresp      each write's response is the contract's (OKAY, SLVERR for
//              INFO, STATUS and the bank the current frame reads, DECERR)
//   rdata      each read returns the contract's word and response (the
//              pending set; STATUS's unused bits 0)
// Environment: a reset in the first clock; everything else is free: pixels,
// gaps, tready, any AXI4-Lite traffic (the AXI rules on the master are not
// assumed), a reset at any clock.
//
// Probes: the p_* wires view the shader's registers; formal/prove_shader.py
// connects them after flatten (Yosys 0.23 reads no hierarchical names).
//
// Parameters: the shader's UNIT, ANGLE_W, COS_W, BUMP_LOG2, PERT_W,
// SPEC_A (PIXEL_LH = 0); CHECK as above.
module polardot_shader_formal #(
    parameter integer UNIT      = 0,
    parameter integer ANGLE_W   = 4,
    parameter integer COS_W     = 8,
    parameter integer BUMP_LOG2 = 1,
    parameter integer PERT_W    = 2,
    parameter integer SPEC_A    = 4,
    parameter         CHECK     = "all"
) (
    input wire        clk,
    input wire        rst_n,
    input wire        s_tvalid,
    input wire [55:0] s_tdata,
    input wire        s_tuser,
    input wire        s_tlast,
    input wire        m_tready,
    input wire        awvalid,
    input wire [13:0] awaddr,
    input wire        wvalid,
    input wire [31:0] wdata,
    input wire [ 3:0] wstrb,
    input wire        bready,
    input wire        arvalid,
    input wire [13:0] araddr,
    input wire        rready,
    input wire        tag  // track the pixel transferred now
);
  localparam integer A = ANGLE_W;
  localparam integer C = COS_W;
  localparam integer B = BUMP_LOG2;
  localparam integer P = PERT_W;
  localparam integer S = SPEC_A;
  localparam integer NST = 14;  // the shader's stages P0 .. OU (P3 .. P9 the unit)
  localparam integer CL = 10, LU = 11, CO = 12, OU = 13;
  localparam integer DEPTH = NST + 2;  // places: the input spare, P0 .. OU, the output spare
  localparam integer KW = 6 * A;  // the unit's key
  localparam integer RELOAD = (UNIT == 1) ? (1 << (A - 2)) + 7 : (UNIT == 2) ? 5 : 0;
  localparam integer NW = (RELOAD > 1) ? $clog2(RELOAD) : 1;

  localparam ALL = (CHECK == "all");
  localparam PROPS = ALL || (CHECK == "props");  // every property, no stage invariant
  localparam COVERS = (CHECK == "covers");  // every cover
  // The stage invariants: asserted in the proof; with the covers too, where
  // prove_shader.py turns them into assumptions (they hold in every
  // reachable state, as the proof shows), which bmc3 needs to reach the deep
  // covers of UNIT 1 in time.
  localparam INV = ALL || COVERS;
  `define SHADER_CHECK(name) (PROPS || CHECK == name)
  `define SHADER_COVER(name) (COVERS || CHECK == {"cover_", name})

  // ------------------------------------------------------------------ the shader
  wire        s_tready, m_tvalid, m_tuser, m_tlast;
  wire [23:0] m_tdata;
  wire        awready, wready, bvalid, arready, rvalid;
  wire [ 1:0] bresp, rresp;
  wire [31:0] rdata;
  polardot_shader #(
      .ANGLE_W  (ANGLE_W),
      .COS_W    (COS_W),
      .UNIT     (UNIT),
      .PIXEL_LH (0),
      .BUMP_LOG2(BUMP_LOG2),
      .PERT_W   (PERT_W),
      .SPEC_A   (SPEC_A),
      .PROM_FILE("(free: formal/polardot_shader_dot_free.v)"),
      .BUMP_FILE("(free: formal/polardot_ram_free.v)"),
      .SPEC_FILE("(free: formal/polardot_ram_free.v)")
  ) dut (
      .clk_i(clk), .rst_ni(rst_n),
      .s_axis_tvalid(s_tvalid), .s_axis_tready(s_tready), .s_axis_tdata(s_tdata),
      .s_axis_tuser(s_tuser), .s_axis_tlast(s_tlast),
      .m_axis_tvalid(m_tvalid), .m_axis_tready(m_tready), .m_axis_tdata(m_tdata),
      .m_axis_tuser(m_tuser), .m_axis_tlast(m_tlast),
      .s_axil_awvalid(awvalid), .s_axil_awready(awready), .s_axil_awaddr(awaddr),
      .s_axil_wvalid(wvalid), .s_axil_wready(wready), .s_axil_wdata(wdata),
      .s_axil_wstrb(wstrb), .s_axil_bvalid(bvalid), .s_axil_bready(bready),
      .s_axil_bresp(bresp), .s_axil_arvalid(arvalid), .s_axil_arready(arready),
      .s_axil_araddr(araddr), .s_axil_rvalid(rvalid), .s_axil_rready(rready),
      .s_axil_rdata(rdata), .s_axil_rresp(rresp));

  // ------------------------------------------------------------------ probes
  // Connected by formal/prove_shader.py after flatten; each says what it views.
  (* keep *) wire             p_in_spare_valid;  // u_in_skid.spare_valid_q: a pixel not taken in
  (* keep *) wire [     57:0] p_in_spare;  // ... the word {tlast, tuser, tdata}
  (* keep *) wire             p_out_spare_valid;  // u_out_skid.spare_valid_q
  (* keep *) wire [     25:0] p_out_spare;  // ... {tlast, tuser, tdata}
  (* keep *) wire [  NST-1:0] p_valid;  // valid_q: stage Pk holds a pixel
  (* keep *) wire [  NST-1:0] p_sof, p_eol, p_fg;  // sof_q, eol_q, fg_q
  (* keep *) wire             p_latched;  // latched_q
  (* keep *) wire             p_latch;  // latch: the active set loads
  (* keep *) wire             p_take;  // take: a pixel enters P0
  (* keep *) wire [    A-1:0] p_alpha0, p_beta0, p_alpha1, p_beta1, p_alpha_p, p_beta_p;
  (* keep *) wire [    B-1:0] p_u0, p_v0;
  (* keep *) wire [  2*P-1:0] p_bump;  // u_bump's read word {d_beta, d_alpha}
  (* keep *) wire [(2*P<<(2*B))-1:0] p_bump_words;  // u_bump's contents
  (* keep *) wire [(8<<(S+1))-1:0]   p_spec_words;  // u_spec's contents
  (* keep *) wire [      7:0] p_spec;  // u_spec's read word
  (* keep *) wire signed [C+1:0] p_nl, p_nh;  // the unit's results
  (* keep *) wire [  7*KW-1:0] p_line;  // the unit's stages (stand-in line)
  (* keep *) wire [      6:0] p_clean;  // ... clean (stand-in)
  (* keep *) wire [   KW-1:0] p_key;  // ... its last stage's key
  (* keep *) wire             p_ok;  // ... its results are f(key)
  (* keep *) wire             p_busy;  // ... reloads
  (* keep *) wire [   NW-1:0] p_n;  // ... the reload's clock
  (* keep *) wire [  4*A-1:0] p_gen;  // ... L and H the reload saw
  (* keep *) wire             p_gen_ok;
  (* keep *) wire [      C:0] p_d_q;
  (* keep *) wire             p_lit_q;
  (* keep *) wire [    C+8:0] p_lum_q;
  (* keep *) wire [     15:0] p_sp_q, p_sp2_q;
  (* keep *) wire [   C+16:0] p_col_r, p_col_g, p_col_b;
  (* keep *) wire [     23:0] p_rgb_q;
  // The register port (u_regs): the pending and active sets, its request.
  (* keep *) wire [  2*A-1:0] p_light_p, p_half_p, p_light_a, p_half_a;
  (* keep *) wire [     23:0] p_colour_p, p_weights_p, p_bg_p, p_colour_a, p_weights_a, p_bg_a;
  (* keep *) wire             p_bank_p, p_bank_a, p_pending;
  (* keep *) wire             p_aw_full, p_w_full;
  (* keep *) wire [     13:0] p_awaddr_q;
  (* keep *) wire [     31:0] p_wdata_q;
  (* keep *) wire [      3:0] p_wstrb_q;

  // ------------------------------------------------------------------ the register map
  // A configuration: {bank, background, weights, colour, half, light}.
  localparam integer O_LIGHT = 0, O_HALF = 2 * A, O_COLOUR = 4 * A, O_WEIGHTS = 4 * A + 24,
                     O_BG = 4 * A + 48, O_BANK = 4 * A + 72, CFG_W = 4 * A + 73;
  localparam [CFG_W-1:0] CFG_RESET = {1'b0, 24'h000000, 8'd128, 8'd102, 8'd26, 24'hC0C0C0,
                                      {4 * A{1'b0}}};
  localparam [1:0] OKAY = 2'b00, SLVERR = 2'b10, DECERR = 2'b11;
  localparam [13:0] TABLE = 14'h2000;  // SPEC[bank][i] at TABLE + 4 (bank 2^S + i)

  function [31:0] bytes(input [31:0] old, input [31:0] data, input [3:0] strb);
    integer k;
    begin
      for (k = 0; k < 4; k = k + 1) bytes[8*k+:8] = strb[k] ? data[8*k+:8] : old[8*k+:8];
    end
  endfunction
  function [31:0] angles(input [2*A-1:0] pair);  // {beta, alpha}: [16+A-1:16], [A-1:0]
    begin
      angles = 32'd0;
      angles[0+:A] = pair[0+:A];
      angles[16+:A] = pair[A+:A];
    end
  endfunction
  function [2*A-1:0] pair(input [31:0] image);
    pair = {image[16+:A], image[0+:A]};
  endfunction
  function is_table(input [13:0] addr);  // 2 banks of 2^S words from TABLE
    is_table = addr >= TABLE && addr < TABLE + (1 << (S + 3));
  endfunction
  function [S:0] table_word(input [13:0] addr);  // {bank, i}
    reg [13:0] off;
    begin
      off = addr - TABLE;
      table_word = off[2+:S+1];
    end
  endfunction
  // The pending set after a committed write (registers only; the table apart).
  function [CFG_W-1:0] written(input [CFG_W-1:0] cfg, input [13:0] addr, input [31:0] data,
                               input [3:0] strb);
    reg [31:0] img;
    begin
      written = cfg;
      if (addr < 14'h0020) begin
        if (addr[4:2] == 3'd1)
          written[O_LIGHT+:2*A] = pair(bytes(angles(cfg[O_LIGHT+:2*A]), data, strb));
        if (addr[4:2] == 3'd2)
          written[O_HALF+:2*A] = pair(bytes(angles(cfg[O_HALF+:2*A]), data, strb));
        if (addr[4:2] == 3'd3) begin
          img = bytes({8'd0, cfg[O_COLOUR+:24]}, data, strb);
          written[O_COLOUR+:24] = img[23:0];
        end
        if (addr[4:2] == 3'd4) begin
          img = bytes({8'd0, cfg[O_WEIGHTS+:24]}, data, strb);
          written[O_WEIGHTS+:24] = img[23:0];
        end
        if (addr[4:2] == 3'd5) begin
          img = bytes({8'd0, cfg[O_BG+:24]}, data, strb);
          written[O_BG+:24] = img[23:0];
        end
        if (addr[4:2] == 3'd6) begin
          img = bytes({31'd0, cfg[O_BANK]}, data, strb);
          written[O_BANK] = img[0];
        end
      end
    end
  endfunction
  function [1:0] write_resp(input [13:0] addr, input frame_bank);
    begin
      if (addr < 14'h0020) write_resp = (addr[4:2] == 3'd0 || addr[4:2] == 3'd7) ? SLVERR : OKAY;
      else if (is_table(addr)) write_resp = (table_word(addr) >> S) == frame_bank ? SLVERR : OKAY;
      else write_resp = DECERR;
    end
  endfunction
  localparam [31:0] INFO = (B << 24) | (S << 20) | (UNIT << 16) | (C << 8) | A;
  function [33:0] read_word(input [13:0] addr, input [CFG_W-1:0] cfg);  // {rresp, rdata}
    begin
      read_word = {OKAY, 32'd0};
      if (addr < 14'h0020) begin
        case (addr[4:2])
          3'd0: read_word[31:0] = INFO;
          3'd1: read_word[31:0] = angles(cfg[O_LIGHT+:2*A]);
          3'd2: read_word[31:0] = angles(cfg[O_HALF+:2*A]);
          3'd3: read_word[31:0] = {8'd0, cfg[O_COLOUR+:24]};
          3'd4: read_word[31:0] = {8'd0, cfg[O_WEIGHTS+:24]};
          3'd5: read_word[31:0] = {8'd0, cfg[O_BG+:24]};
          3'd6: read_word[31:0] = {31'd0, cfg[O_BANK]};
          default: read_word[31:0] = 32'd0;  // STATUS: checked in its fixed bits only
        endcase
      end else begin
        read_word[33:32] = is_table(addr) ? SLVERR : DECERR;
      end
    end
  endfunction

  // ------------------------------------------------------------------ environment
  reg past_valid = 1'b0;
  always @(posedge clk) past_valid <= 1'b1;
  always @(*) begin
    if (!past_valid) assume (!rst_n);
  end

  // ------------------------------------------------------------------ the register reference
  // A write commits on the edge that raises bvalid; the harness sees it in
  // the clock bvalid is first high (b_rise), so its state "now" is its
  // registers with that write applied.
  wire in_fire = rst_n && s_tvalid && s_tready;  // a pixel transferred in
  wire out_fire = rst_n && m_tvalid && m_tready;  // ... out
  wire aw_fire = rst_n && awvalid && awready;
  wire w_fire = rst_n && wvalid && wready;
  wire ar_fire = rst_n && arvalid && arready;
  reg bvalid_prev = 1'b0, rvalid_prev = 1'b0, ar_prev = 1'b0;
  wire b_rise = rst_n && bvalid && !bvalid_prev;  // a response, in the clock after its commit
  wire r_rise = rst_n && rvalid && !rvalid_prev;
  reg h_aw = 1'b0, h_w = 1'b0;  // the request's address, its data, came
  reg [13:0] h_awaddr;
  reg [31:0] h_wdata;
  reg [ 3:0] h_wstrb;
  reg [CFG_W-1:0] sh_q = CFG_RESET;  // the pending set, as the writes responded to left it
  reg [CFG_W-1:0] fr_q = CFG_RESET;  // the configuration of the frame last started
  wire [CFG_W-1:0] sh_now = b_rise ? written(sh_q, h_awaddr, h_wdata, h_wstrb) : sh_q;
  // The specular word at one free address, t_saddr: the tracked pixel's.
  (* anyconst *) wire [S:0] t_saddr;
  function [7:0] spec_word(input [(8<<(S+1))-1:0] words, input [S:0] i);
    integer j;
    begin
      spec_word = 0;
      for (j = 0; j < (1 << (S + 1)); j = j + 1) if (i == j) spec_word = words[j*8+:8];
    end
  endfunction
  wire [7:0] t_spec_word = spec_word(p_spec_words, t_saddr);  // the table's SPEC[t_saddr] now
  reg  [7:0] spec_q;  // SPEC[t_saddr]: free at time 0, as the table
  // A write to it that the contract lets through: seen by its response, or
  // cut by a reset that came in the clock after its commit (the table has no
  // reset and the response is lost): then the word is the old one or the new.
  wire       spec_to = is_table(h_awaddr) && h_wstrb[0] && table_word(h_awaddr) == t_saddr &&
                       (t_saddr >> S) != fr_q[O_BANK];
  wire       spec_hit = b_rise && spec_to;
  wire       spec_cut = !rst_n && h_aw && h_w && spec_to &&
                        t_spec_word == h_wdata[7:0];
  wire [7:0] spec_now = (spec_hit || spec_cut) ? h_wdata[7:0] : spec_q;
  always @(*) begin
    if (!past_valid) assume (spec_q == t_spec_word);
  end
  reg [33:0] r_exp_q;  // the read's {rresp, rdata}
  reg        r_status_q;  // ... of STATUS
  always @(posedge clk) begin
    bvalid_prev <= rst_n && bvalid;
    rvalid_prev <= rst_n && rvalid;
    ar_prev     <= ar_fire;
    spec_q      <= spec_now;
    if (ar_fire) begin
      r_exp_q    <= read_word(araddr, sh_now);
      r_status_q <= araddr < 14'h0020 && araddr[4:2] == 3'd7;
    end
    if (!rst_n) begin
      h_aw <= 1'b0;
      h_w  <= 1'b0;
      sh_q <= CFG_RESET;
      fr_q <= CFG_RESET;
    end else begin
      h_aw <= (h_aw && !b_rise) || aw_fire;
      h_w  <= (h_w && !b_rise) || w_fire;
      if (aw_fire) h_awaddr <= awaddr;
      if (w_fire) begin
        h_wdata <= wdata;
        h_wstrb <= wstrb;
      end
      sh_q <= sh_now;
      if (in_fire && s_tuser) fr_q <= sh_now;  // a frame starts: its configuration
    end
  end

  // ------------------------------------------------------------------ the tracked pixel
  (* anyconst *) wire [A-1:0] t_alpha, t_beta;
  (* anyconst *) wire [B-1:0] t_u, t_v;
  (* anyconst *) wire t_fg, t_user, t_last;
  (* anyconst *) wire signed [C+1:0] t_nl, t_nh;  // the unit's results at its key

  localparam integer CAPACITY = DEPTH;
  reg  [4:0] in_flight = 0;  // pixels transferred in and not out
  reg        f_inside = 1'b0;  // the tracked pixel is inside
  reg  [4:0] f_ahead = 0;  // pixels inside ahead of it
  reg  [CFG_W-1:0] t_cfg_q;  // its frame's configuration
  reg  [7:0] t_spec_q;  // its specular word
  reg        f_saw_stall = 1'b0, f_was_behind = 1'b0;  // for the covers
  wire       tag_now = in_fire && tag && !f_inside;
  wire [CFG_W-1:0] frame_now = s_tuser ? sh_now : fr_q;  // the pixel transferred now gets this

  // The contract's arithmetic for the tracked pixel (docs/formats.md, steps 1-7).
  // One word of a table's contents (a loop: smaller than an indexed part select).
  function [2*P-1:0] bump_word(input [(2*P<<(2*B))-1:0] words, input [2*B-1:0] i);
    integer j;
    begin
      bump_word = 0;
      for (j = 0; j < (1 << (2 * B)); j = j + 1) if (i == j) bump_word = words[j*2*P+:2*P];
    end
  endfunction
  wire [2*P-1:0] t_bump = bump_word(p_bump_words, {t_v, t_u});  // BUMP[v][u], {d_beta, d_alpha}
  wire [A-1:0] t_ap = t_alpha + {{(A - P) {t_bump[P-1]}}, t_bump[P-1:0]};  // mod 2^A
  wire [A-1:0] t_bp = t_beta + {{(A - P) {t_bump[2*P-1]}}, t_bump[P+:P]};
  wire [KW-1:0] t_key = {t_cfg_q[O_HALF+:2*A], t_cfg_q[O_LIGHT+:2*A], t_bp, t_ap};
  function [C:0] clamp(input signed [C+1:0] x);  // min(max(x, 0), 2^C)
    begin
      if (x < 0) clamp = 0;
      else if (x > (1 << C)) clamp = 1 << C;
      else clamp = x;
    end
  endfunction
  wire [C:0] r_d = clamp(t_nl);
  wire [C:0] r_h = clamp(t_nh);
  wire [C:0] r_hs = r_h >> (C - S);
  wire [S-1:0] r_i = (r_hs > (1 << S) - 1) ? (1 << S) - 1 : r_hs;
  wire r_lit = t_nl > 0;
  wire [7:0] r_s = r_lit ? t_spec_q : 8'd0;
  wire [7:0] r_ka = t_cfg_q[O_WEIGHTS+:8], r_kd = t_cfg_q[O_WEIGHTS+8+:8];
  wire [7:0] r_ks = t_cfg_q[O_WEIGHTS+16+:8];
  wire [7:0] r_base_r = t_cfg_q[O_COLOUR+:8], r_base_g = t_cfg_q[O_COLOUR+8+:8];
  wire [7:0] r_base_b = t_cfg_q[O_COLOUR+16+:8];
  // The products are the free constants t_p_* (see "The products" below).
  wire [C+8:0] r_lum = (r_ka << C) + t_p_lum;  // ka 2^C + kd d, < 510 2^C
  wire [15:0] r_sp = t_p_sp;  // ks s
  wire [C+16:0] r_col_r = t_p_col_r;  // base_r lum
  wire [C+16:0] r_col_g = t_p_col_g;
  wire [C+16:0] r_col_b = t_p_col_b;
  function [7:0] level(input [C+16:0] col, input [15:0] sp);  // min(255, (t + 2^(C+6)) >> (C+7))
    reg [C+18:0] t;
    begin
      t = col + (sp << C) + (1 << (C + 6));
      level = (t >> (C + 7)) > 255 ? 8'd255 : t[C+7+:8];
    end
  endfunction
  // ------------------------------------------------------------------ the products
  // The shader's five multiplications (kd d, ks s, base_k lum) are free but
  // consistent, as MUL1 in formal/polardot_formal.sv: formal/prove_shader.py
  // deletes each $mul cell of rtl/polardot_shader.v (after checking that it
  // is an exact unsigned product: Y as wide as A and B together) and drives
  // its output with p_mul_*_y here, which is the free constant t_p_* when
  // its operands are the contract's for the tracked pixel and any value
  // otherwise.  The contract uses the same t_p_*, bounded as a product of
  // its operands' ranges is.  So the proof holds for the real products, and
  // checks that each multiplier gets the right operands and that its
  // product is used right; that `*` multiplies is not in question (and the
  // whole arithmetic is simulated against the golden model, tb/shade).
  // ABC's SAT cannot equate two copies of an 8 x 17 multiplier on equal
  // operands (a miter of one pair did not finish in minutes).
  (* anyconst *) wire [C+8:0] t_p_lum;  // kd * d
  (* anyconst *) wire [15:0] t_p_sp;  // ks * s
  (* anyconst *) wire [C+16:0] t_p_col_r, t_p_col_g, t_p_col_b;  // base_k * lum
  (* keep *) wire [7:0] p_mul_lum_a, p_mul_sp_a, p_mul_sp_b, p_mul_col_r_a, p_mul_col_g_a,
                        p_mul_col_b_a;
  (* keep *) wire [C:0] p_mul_lum_b;
  (* keep *) wire [C+8:0] p_mul_col_r_b, p_mul_col_g_b, p_mul_col_b_b;
  (* anyseq *) wire [C+8:0] any_lum;
  (* anyseq *) wire [15:0] any_sp;
  (* anyseq *) wire [C+16:0] any_col_r, any_col_g, any_col_b;
  // While the tracked pixel is inside: at its operands, its products.
  (* keep *) wire [C+8:0] p_mul_lum_y =
      (f_inside && p_mul_lum_a == r_kd && p_mul_lum_b == r_d) ? t_p_lum : any_lum;
  (* keep *) wire [15:0] p_mul_sp_y =
      (f_inside && p_mul_sp_a == r_ks && p_mul_sp_b == r_s) ? t_p_sp : any_sp;
  (* keep *) wire [C+16:0] p_mul_col_r_y =
      (f_inside && p_mul_col_r_a == r_base_r && p_mul_col_r_b == r_lum) ? t_p_col_r : any_col_r;
  (* keep *) wire [C+16:0] p_mul_col_g_y =
      (f_inside && p_mul_col_g_a == r_base_g && p_mul_col_g_b == r_lum) ? t_p_col_g : any_col_g;
  (* keep *) wire [C+16:0] p_mul_col_b_y =
      (f_inside && p_mul_col_b_a == r_base_b && p_mul_col_b_b == r_lum) ? t_p_col_b : any_col_b;
  // What a product of those operands can be, known without multiplying: 0
  // when an operand is 0, else at most a times b's bound (d <= 2^C,
  // s <= 255, lum < 2^(C+9)), by shifts.  Assumed while the pixel is inside.
  always @(*) begin
    if (f_inside) begin
      assume ((r_kd == 0 || r_d == 0) ? t_p_lum == 0 : t_p_lum <= ({1'b0, r_kd} << C));
      assume ((r_ks == 0 || r_s == 0) ? t_p_sp == 0 : t_p_sp <= ({r_ks, 8'd0} - r_ks));
      assume ((r_base_r == 0 || r_lum == 0) ? t_p_col_r == 0
                                            : t_p_col_r <= ({r_base_r, {(C + 9) {1'b0}}} - r_base_r));
      assume ((r_base_g == 0 || r_lum == 0) ? t_p_col_g == 0
                                            : t_p_col_g <= ({r_base_g, {(C + 9) {1'b0}}} - r_base_g));
      assume ((r_base_b == 0 || r_lum == 0) ? t_p_col_b == 0
                                            : t_p_col_b <= ({r_base_b, {(C + 9) {1'b0}}} - r_base_b));
    end
  end

  wire [7:0] bg_r = t_cfg_q[O_BG+:8], bg_g = t_cfg_q[O_BG+8+:8], bg_b = t_cfg_q[O_BG+16+:8];
  wire [23:0] r_rgb = t_fg ? {level(r_col_r, r_sp), level(r_col_b, r_sp), level(r_col_g, r_sp)}
                           : {bg_r, bg_b, bg_g};  // {red, blue, green}

  always @(*) begin
    if (tag_now) begin
      assume (s_tdata[0+:A] == t_alpha && s_tdata[16+:A] == t_beta && s_tdata[32+:B] == t_u &&
              s_tdata[40+:B] == t_v && s_tdata[48] == t_fg && s_tuser == t_user &&
              s_tlast == t_last);
      // t_saddr is the tracked pixel's specular address (t_saddr is free: every address is one).
      assume (t_saddr == {frame_now[O_BANK], r_i});
    end
    // The unit's contract: at the tracked key, its results are t_nl and t_nh.
    if (p_ok && p_key == t_key) assume (p_nl == t_nl && p_nh == t_nh);
  end

  always @(posedge clk) begin
    if (!rst_n) begin
      in_flight <= 0;
      f_inside  <= 1'b0;
      f_ahead   <= 0;
    end else begin
      in_flight <= in_flight + in_fire - out_fire;
      if (f_inside) begin
        if (out_fire && f_ahead == 0) f_inside <= 1'b0;
        if (out_fire && f_ahead != 0) f_ahead <= f_ahead - 1'b1;
        f_saw_stall <= f_saw_stall || (m_tvalid && !m_tready && f_ahead == 0);
      end else if (tag_now) begin
        f_inside     <= 1'b1;
        f_ahead      <= in_flight - out_fire;
        f_saw_stall  <= 1'b0;
        f_was_behind <= (in_flight - out_fire) != 0;
        t_cfg_q      <= frame_now;
        t_spec_q     <= spec_now;
      end
    end
  end
  wire f_oldest = f_inside && f_ahead == 0;

  // ------------------------------------------------------------------ where the tracked pixel is
  // sv: one bit per place, bit 0 the output spare (the oldest), bit NST - k
  // stage Pk, bit DEPTH - 1 the input spare.  The tracked pixel is in place
  // j when j holds one and f_ahead places below j do.
  wire [DEPTH-1:0] sv;
  genvar k;
  generate
    for (k = 0; k < NST; k = k + 1) begin : g_sv
      assign sv[NST-k] = p_valid[k];
    end
  endgenerate
  assign sv[0] = p_out_spare_valid;
  assign sv[DEPTH-1] = p_in_spare_valid;
  function [4:0] ones(input [DEPTH-1:0] v, input integer below);
    integer b;
    begin
      ones = 0;
      for (b = 0; b < DEPTH; b = b + 1) if (b < below) ones = ones + v[b];
    end
  endfunction
  wire [DEPTH-1:0] at;
  generate
    for (k = 0; k < DEPTH; k = k + 1) begin : g_at
      assign at[k] = f_inside && sv[k] && ones(sv, k) == f_ahead;
    end
  endgenerate
  wire [NST-1:0] at_p;  // at_p[k]: the tracked pixel is in stage Pk
  generate
    for (k = 0; k < NST; k = k + 1) begin : g_at_p
      assign at_p[k] = at[NST-k];
    end
  endgenerate
  wire at_in = at[DEPTH-1];
  wire at_out = at[0];
  wire in_pipe = |at_p;

  wire [CFG_W-1:0] active = {p_bank_a, p_bg_a, p_weights_a, p_colour_a, p_half_a, p_light_a};
  wire [CFG_W-1:0] pending = {p_bank_p, p_bg_p, p_weights_p, p_colour_p, p_half_p, p_light_p};
  wire sof_wait = p_in_spare_valid && p_in_spare[56];  // a start of frame waits in the input spare
  wire latch = p_latch;

  // ------------------------------------------------------------------ properties
  always @(posedge clk) begin
    if (`SHADER_CHECK("integrity") && rst_n && m_tvalid && f_oldest) begin
      integrity : assert (m_tdata == r_rgb && m_tuser == t_user && m_tlast == t_last);
    end
    if (`SHADER_CHECK("latch") && rst_n && in_pipe) begin
      latch_rule : assert (active == t_cfg_q && t_spec_word == t_spec_q);
    end
    if (`SHADER_CHECK("phantom") && rst_n && m_tvalid) begin
      phantom : assert (in_flight != 0);
    end
    if (`SHADER_CHECK("bounded")) begin
      bounded : assert (in_flight <= CAPACITY);
    end
    if (`SHADER_CHECK("accept") && rst_n && in_flight == 0) begin
      accept : assert (s_tready);
    end
    if (`SHADER_CHECK("hold") && past_valid && $past(rst_n) && rst_n &&
        $past(m_tvalid && !m_tready)) begin
      hold : assert (m_tvalid && m_tdata == $past(m_tdata) && m_tuser == $past(m_tuser) &&
                     m_tlast == $past(m_tlast));
    end
    if (`SHADER_CHECK("in_reset") && !rst_n) begin
      in_reset : assert (!s_tready && !m_tvalid && !awready && !wready && !arready && !bvalid &&
                         !rvalid);
    end
    if (`SHADER_CHECK("unit_env") && rst_n) begin
      unit_env : assert ((!latch || p_valid == 0) && !(p_busy && p_take) &&
                         (!past_valid || !$past(rst_n) || $past(latch) ||
                          {p_half_a, p_light_a} == $past({p_half_a, p_light_a})));
    end
    if (`SHADER_CHECK("axil_hold") && past_valid && $past(rst_n) && rst_n) begin
      if ($past(bvalid && !bready)) axil_hold_b : assert (bvalid && bresp == $past(bresp));
      if ($past(rvalid && !rready))
        axil_hold_r : assert (rvalid && rdata == $past(rdata) && rresp == $past(rresp));
    end
    if (`SHADER_CHECK("axil_one") && rst_n) begin
      axil_one_b : assert (!b_rise || (h_aw && h_w));
      axil_one_r : assert (r_rise == ar_prev);
    end
    if (`SHADER_CHECK("bresp") && b_rise) begin
      bresp_ok : assert (bresp == write_resp(h_awaddr, fr_q[O_BANK]));
    end
    if (`SHADER_CHECK("rdata") && rst_n && ar_prev) begin
      rdata_ok : assert ({rresp, rdata} == r_exp_q || (r_status_q && rresp == OKAY &&
                                                       rdata[15:3] == 13'd0));
    end
  end

  // ------------------------------------------------------------------ covers
  // Each must be reached (prove_shader.py requires a trace).
  reg w_first = 1'b0;  // the request's data came before its address
  always @(posedge clk) begin
    if (!rst_n || b_rise) w_first <= 1'b0;
    else if (h_w && !h_aw) w_first <= 1'b1;
  end
  reg seen_latch = 1'b0;  // a latch with a pending write since the first reset
  reg t_after_latch = 1'b0;  // the tracked pixel came after such a latch
  always @(posedge clk) begin
    if (rst_n && latch) seen_latch <= 1'b1;
    if (tag_now) t_after_latch <= seen_latch || (rst_n && latch);
  end
  always @(posedge clk) begin
    if (`SHADER_COVER("integrity")) begin  // a lit pixel out after a stall, behind another, in a frame a write reached
      c_integrity : assert (!(out_fire && f_oldest && f_saw_stall && f_was_behind && t_fg &&
                              t_cfg_q != CFG_RESET));
    end
    if (`SHADER_COVER("latch")) begin  // a latch while the tracked pixel of the frame before still waits at the output
      c_latch : assert (!(rst_n && at_out && sof_wait && p_pending && t_after_latch));
    end
    if (`SHADER_COVER("reload")) begin  // a pixel out after a latch's reload (UNIT 1, 2: busy ran)
      c_reload : assert (!(out_fire && f_oldest && t_after_latch && t_user));
    end
    if (`SHADER_COVER("phantom")) begin  // the last pixel inside leaves
      c_phantom : assert (!(out_fire && in_flight == 1 && !in_fire));
    end
    if (`SHADER_COVER("bounded")) begin  // the shader full
      c_bounded : assert (!(rst_n && in_flight == CAPACITY));
    end
    if (`SHADER_COVER("accept")) begin  // an empty shader takes a pixel after a delivery
      c_accept : assert (!(past_valid && $past(out_fire) && in_flight == 0 && in_fire));
    end
    if (`SHADER_COVER("hold")) begin  // a held pixel then taken
      c_hold : assert (!(past_valid && $past(rst_n && m_tvalid && !m_tready) && out_fire));
    end
    if (`SHADER_COVER("in_reset")) begin  // a reset with a pixel inside and one offered
      c_in_reset : assert (!(!rst_n && s_tvalid && f_inside));
    end
    if (`SHADER_COVER("unit_env")) begin  // a latch with pixels before it just out
      c_unit_env : assert (!(rst_n && latch && past_valid && $past(out_fire)));
    end
    if (`SHADER_COVER("axil_hold")) begin  // a response held, then taken, of each kind
      c_axil_hold : assert (!(past_valid && $past(bvalid && !bready) && bvalid && bready &&
                              $past(rvalid && !rready) && rvalid && rready));
    end
    if (`SHADER_COVER("axil_one")) begin  // a write whose data came before its address
      c_axil_one : assert (!(b_rise && w_first));
    end
    if (`SHADER_COVER("bresp")) begin  // a refused table write: the bank the frame reads
      c_bresp : assert (!(b_rise && is_table(h_awaddr) && bresp == SLVERR));
    end
    if (`SHADER_COVER("rdata")) begin  // a read of a register a write changed
      c_rdata : assert (!(rst_n && ar_prev && !r_status_q && r_exp_q[33:32] == OKAY &&
                          r_exp_q[31:0] != INFO && r_exp_q[31:0] != 0 &&
                          r_exp_q[31:0] != 32'h00C0C0C0 && r_exp_q[31:0] != 32'h0080661A));
    end
  end

  // ------------------------------------------------------------------ stage invariants
  // Asserted in the proof (CHECK = "all"); assumed with the covers.
  wire [57:0] in_word_t = {t_last, t_user, 7'd0, t_fg, {(8 - B) {1'b0}}, t_v, {(8 - B) {1'b0}},
                           t_u, {(16 - A) {1'b0}}, t_beta, {(16 - A) {1'b0}}, t_alpha};
  wire [57:0] in_mask = {2'b11, 7'd0, 1'b1, {(8 - B) {1'b0}}, {B{1'b1}}, {(8 - B) {1'b0}},
                         {B{1'b1}}, {(16 - A) {1'b0}}, {A{1'b1}}, {(16 - A) {1'b0}}, {A{1'b1}}};
  always @(posedge clk) begin
    // The table has no reset: its word and the reference's agree in reset too.
    if (INV) inv_spec : assert (spec_now == t_spec_word);
    if (INV && rst_n) begin
      inv_count : assert (in_flight == ones(sv, DEPTH));
      inv_present : assert (!f_inside || f_ahead < ones(sv, DEPTH));
      // The register port against the reference.
      inv_pending : assert (pending == sh_now);
      inv_clean : assert (p_pending || active == pending);
      inv_frame : assert (sof_wait || active == fr_q);
      inv_wait : assert (!sof_wait || fr_q == sh_now);
      inv_latched : assert (!p_latched || (sof_wait && !p_pending && active == fr_q));
      inv_aw : assert (p_aw_full == (h_aw && !b_rise) && (!h_aw || p_awaddr_q == h_awaddr));
      inv_w : assert (p_w_full == (h_w && !b_rise) &&
                      (!h_w || (p_wdata_q == h_wdata && p_wstrb_q == h_wstrb)));
      inv_b : assert (!bvalid || !bvalid_prev || (!h_aw && !h_w));
      inv_b2 : assert (!bvalid || (!p_aw_full && !p_w_full));
      inv_r : assert (!ar_prev || (rvalid && !rvalid_prev));
      // The tracked pixel, place by place.
      inv_t_spec : assert (!(at_in || in_pipe) || (spec_now == t_spec_q &&
                                                    t_saddr == {t_cfg_q[O_BANK], r_i}));
      inv_t_cfg : assert (!at_in || (t_user ? (t_cfg_q == fr_q) : (t_cfg_q == fr_q &&
                                                                    active == fr_q)));
      inv_in : assert (!at_in || (p_in_spare & in_mask) == in_word_t);
      inv_p0 : assert (!at_p[0] || {p_alpha0, p_beta0, p_u0, p_v0} == {t_alpha, t_beta, t_u, t_v});
      inv_p1 : assert (!at_p[1] || {p_alpha1, p_beta1, p_bump} == {t_alpha, t_beta, t_bump});
      inv_p2 : assert (!at_p[2] || {p_alpha_p, p_beta_p} == {t_ap, t_bp});
      inv_cl : assert (!at_p[CL] || {p_d_q, p_lit_q, p_spec} == {r_d, r_lit, t_spec_q});
      inv_lu : assert (!at_p[LU] || {p_lum_q, p_sp_q} == {r_lum, r_sp});
      inv_co : assert (!at_p[CO] || {p_col_r, p_col_g, p_col_b, p_sp2_q} ==
                       {r_col_r, r_col_g, r_col_b, r_sp});
      inv_ou : assert (!at_p[OU] || p_rgb_q == r_rgb);
      inv_os : assert (!at_out || p_out_spare == {t_last, t_user, r_rgb});
    end
  end
  generate
    for (k = 0; k < NST; k = k + 1) begin : g_inv_side
      always @(posedge clk) begin
        if (INV && rst_n && at_p[k]) begin
          assert (p_sof[k] == t_user && p_eol[k] == t_last && p_fg[k] == t_fg &&
                             active == t_cfg_q);
        end
      end
    end
    for (k = 1; k <= 7; k = k + 1) begin : g_inv_unit
      always @(posedge clk) begin
        if (INV && rst_n && at_p[2+k]) begin
          assert (p_line[(k-1)*KW+:KW] == t_key && (RELOAD == 0 || p_clean[k-1]));
        end
      end
    end
    if (RELOAD > 0) begin : g_inv_reload
      always @(posedge clk) begin
        if (INV && rst_n) begin
          inv_busy : assert (!p_busy || (p_valid == 0 && p_n <= RELOAD - 1));
          inv_gen : assert ((p_busy && p_n == 0) ||
                            (p_gen_ok && p_gen == {p_half_a, p_light_a}));
        end
      end
    end
  endgenerate

  `undef SHADER_CHECK
  `undef SHADER_COVER
endmodule
`default_nettype wire
