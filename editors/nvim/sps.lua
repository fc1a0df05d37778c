-- Neovim support for stylephase scenes (.sps): filetype detection, the comment string, and
-- TextMate-free highlighting through Vim's syntax groups. Neovim 0.7 or later (Debian 12 has
-- 0.7.2). Use: copy to ~/.config/nvim/lua/sps.lua and `require("sps")` from init.lua, or
-- `:luafile editors/nvim/sps.lua`. docs/editors.md.

-- Filetype: *.sps is a stylephase scene.
if vim.filetype and vim.filetype.add then
  vim.filetype.add({ extension = { sps = "sps" } })
end
local group = vim.api.nvim_create_augroup("stylephase_sps", { clear = true })
-- Neovim 0.7 only consults vim.filetype.add with g:do_filetype_lua set, so say it directly.
vim.api.nvim_create_autocmd({ "BufRead", "BufNewFile" }, {
  group = group,
  pattern = "*.sps",
  callback = function() vim.bo.filetype = "sps" end,
})

-- Comments are `# ...` to the end of the line; two-space indentation like `stylephase fmt`.
vim.api.nvim_create_autocmd("FileType", {
  group = group,
  pattern = "sps",
  callback = function()
    vim.bo.commentstring = "# %s"
    vim.bo.comments = ":#"
    vim.bo.shiftwidth = 2
    vim.bo.expandtab = true
    -- Simple syntax highlighting (the VS Code grammar, editors/vscode/, is the tested one).
    vim.cmd([[
      syntax clear
      syntax match spsComment "#.*$"
      syntax region spsString start=+"+ skip=+\\.+ end=+"\|$+
      syntax match spsNumber "\<\d\+\(\.\d*\)\=\([eE][+-]\=\d\+\)\=\>"
      syntax keyword spsDecl body link coupling model sensor estimator controller oscillator style
      syntax keyword spsDecl experiment param point contact state output world figure ground integrator
      syntax keyword spsDecl template oscillator_type
      syntax keyword spsKeyword import for in input gain offset fall metric sweep from to when
      syntax keyword spsConstant pi t true false
      highlight default link spsComment Comment
      highlight default link spsString String
      highlight default link spsNumber Number
      highlight default link spsDecl Keyword
      highlight default link spsKeyword Statement
      highlight default link spsConstant Constant
    ]])
  end,
})

-- FUTURE, NOT YET IMPLEMENTED: `stylephase lsp` (a language server over stdio, issue 29) does
-- not exist yet. When it does, this starts it for every .sps buffer; until then it is off
-- unless vim.g.stylephase_lsp is set (and then fails with "unknown subcommand 'lsp'").
-- vim.lsp.start needs Neovim 0.8 or later.
if vim.g.stylephase_lsp then
  vim.api.nvim_create_autocmd("FileType", {
    group = group,
    pattern = "sps",
    callback = function(args)
      vim.lsp.start({
        name = "stylephase",
        cmd = { vim.g.stylephase_executable or "stylephase", "lsp" },
        root_dir = vim.fs.dirname(vim.api.nvim_buf_get_name(args.buf)),
      })
    end,
  })
end
