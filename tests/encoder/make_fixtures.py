"""Writes the encoder tests' fixtures into a folder (run with Debian's /usr/bin/python3).

usage: make_fixtures.py OUT_DIR IMAGES_U8 N H W

IMAGES_U8 holds N x H x W x 3 uint8 RGB images (raw bytes). Writes, for each published checkpoint
format, a file of that structure and `<name>_ref.npy`, torchvision's float32 forward of those
weights on the images (N x D, computed in float64), plus files that are bad in one way each, a PNG folder and a
demonstration HDF5 file.
"""
import collections
import copy
import os
import sys

import numpy as np
import torch
import torchvision

out, images_path, n, h, w = sys.argv[1], sys.argv[2], *map(int, sys.argv[3:6])
torch.set_num_threads(2)
images = np.fromfile(images_path, dtype=np.uint8).reshape(n, h, w, 3)
MEAN = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
STD = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)


def preprocess(x):
    x = torch.from_numpy(x).permute(0, 3, 1, 2).float() / 255.0
    return (x - MEAN) / STD


def realistic(model, seed):
    """Random weights with BatchNorm statistics calibrated on random inputs, so that activations
    have the scale of a trained network (a fresh init grows them with depth)."""
    g = torch.Generator().manual_seed(seed)
    last = set()  # the BatchNorm closing each residual branch: small scale, as in trained networks
    for m in model.modules():
        if isinstance(m, torchvision.models.resnet.Bottleneck):
            last.add(m.bn3)
        elif isinstance(m, torchvision.models.resnet.BasicBlock):
            last.add(m.bn2)
    for m in model.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            lo, hi = (0.05, 0.3) if m in last else (0.5, 1.5)
            m.weight.data = lo + (hi - lo) * torch.rand(m.weight.shape, generator=g)
            m.bias.data = 0.1 * torch.randn(m.bias.shape, generator=g)
            m.momentum = None
            m.reset_running_stats()
    model.train()
    with torch.no_grad():
        model(torch.randn(4, 3, 64, 64, generator=g))
    model.eval()
    return model


def backbone(depth, seed):
    torch.manual_seed(seed)
    m = getattr(torchvision.models, "resnet%d" % depth)()
    return realistic(m, seed)


def features(model, head=None):
    """torchvision's forward without fc, in float64 so that the reference carries no rounding error
    of its own (the model is left in float32)."""
    m = copy.deepcopy(model).double()
    with torch.no_grad():
        f = torch.flatten(torch.nn.Sequential(*list(m.children())[:-1])(preprocess(images).double()), 1)
        if head is not None:
            f = copy.deepcopy(head).double()(f)
    return f.numpy().astype(np.float32)


def ref(name, f):
    np.save(os.path.join(out, name + "_ref.npy"), f)


def without_fc(sd):
    return collections.OrderedDict((k, v) for k, v in sd.items() if not k.startswith("fc."))


def prefixed(prefix, sd):
    return collections.OrderedDict((prefix + k, v) for k, v in sd.items())


def optimizer_state(model):
    opt = torch.optim.SGD(list(model.parameters())[:2], lr=0.1, momentum=0.9)
    return opt.state_dict()


# torchvision ImageNet: a plain state_dict with fc, ResNet-50 and ResNet-18.
r50 = backbone(50, 1)
torch.save(r50.state_dict(), os.path.join(out, "imagenet50.pth"))
ref("imagenet50", features(r50))
r18 = backbone(18, 2)
torch.save(r18.state_dict(), os.path.join(out, "imagenet18.pth"))
ref("imagenet18", features(r18))

# R3M: {'r3m': DataParallel state_dict with module.convnet.* and other heads}.
r3m = backbone(18, 3)
sd = prefixed("module.convnet.", without_fc(r3m.state_dict()))
sd["module.lang_enc.proj.weight"] = torch.randn(4, 4)
torch.save({"r3m": sd, "optimizer": optimizer_state(r3m)}, os.path.join(out, "r3m.pth"))
ref("r3m", features(r3m))

# VIP: {'vip': module.convnet.* including the Linear(2048, 1024) as convnet.fc}.
vip = backbone(50, 4)
vip.fc = torch.nn.Linear(2048, 1024)
torch.save({"vip": prefixed("module.convnet.", vip.state_dict()), "optimizer": optimizer_state(vip)},
           os.path.join(out, "vip.pth"))
ref("vip", features(vip, head=vip.fc))

# MoCo v2: {'state_dict': module.encoder_q.* (MLP fc head) and module.encoder_k.*, queue}.
q, k = backbone(18, 5), backbone(18, 6)
for m in (q, k):
    m.fc = torch.nn.Sequential(torch.nn.Linear(512, 512), torch.nn.ReLU(), torch.nn.Linear(512, 128))
sd = prefixed("module.encoder_q.", q.state_dict())
sd.update(prefixed("module.encoder_k.", k.state_dict()))
sd["module.queue"] = torch.randn(128, 64)
sd["module.queue_ptr"] = torch.zeros(1, dtype=torch.long)
torch.save({"epoch": 200, "arch": "resnet18", "state_dict": sd, "optimizer": optimizer_state(q)},
           os.path.join(out, "mocov2.pth.tar"))
ref("mocov2", features(q))

# VICReg: the backbone state_dict alone.
vic = backbone(18, 7)
torch.save(without_fc(vic.state_dict()), os.path.join(out, "vicreg.pth"))
ref("vicreg", features(vic))

# The project's own checkpoint.
mot = backbone(18, 8)
torch.save({"format": "motionbench-encoder", "version": 1, "arch": "resnet18", "input_size": h,
            "backbone": without_fc(mot.state_dict())}, os.path.join(out, "motion.pth"))
ref("motion", features(mot))

# Bad files, each wrong in one way. Errors of the file itself are found before the keys are
# matched, so those files hold only a few tensors (2 MB) to keep the fixtures small.
small = collections.OrderedDict((k, v) for k, v in r18.state_dict().items()
                                if k in ("conv1.weight", "bn1.weight", "layer1.0.conv1.weight", "layer4.0.conv2.weight"))
torch.save(small, os.path.join(out, "small.pth"))
good = open(os.path.join(out, "small.pth"), "rb").read()
open(os.path.join(out, "bad_truncated.pth"), "wb").write(good[: len(good) // 2])
open(os.path.join(out, "bad_tail_cut.pth"), "wb").write(good[:-100])
corrupt = bytearray(good)
for i in range(len(good) // 2, len(good) // 2 + 64):
    corrupt[i] ^= 0x5A
open(os.path.join(out, "bad_corrupt.pth"), "wb").write(bytes(corrupt))
open(os.path.join(out, "bad_empty.pth"), "wb").write(b"")
open(os.path.join(out, "bad_garbage.pth"), "wb").write(np.random.RandomState(0).bytes(5000))
torch.save(small, os.path.join(out, "bad_legacy.pth"), _use_new_zipfile_serialization=False)
sd = collections.OrderedDict(small)
sd["layer1.0.conv1.weight"] = "not a tensor"
torch.save(sd, os.path.join(out, "bad_value.pth"))
sd = without_fc(r18.state_dict())
sd["layer2.0.conv1.weight"] = torch.zeros(128, 64, 5, 5)
torch.save(sd, os.path.join(out, "bad_shape.pth"))
sd = without_fc(r18.state_dict())
del sd["layer3.1.bn2.running_var"]
torch.save(sd, os.path.join(out, "bad_missing.pth"))
sd = without_fc(r18.state_dict())
sd["layer4.1.extra.weight"] = torch.zeros(3)
torch.save(sd, os.path.join(out, "bad_unexpected.pth"))
sd = without_fc(r18.state_dict())
sd["conv1.weight"] = torch.full_like(sd["conv1.weight"], float("nan"))
torch.save(sd, os.path.join(out, "bad_nan.pth"))
sd = without_fc(r18.state_dict())
sd["layer2.1.bn1.running_var"] = sd["layer2.1.bn1.running_var"].clone()  # not the model's own buffer
sd["layer2.1.bn1.running_var"][3] = float("inf")
torch.save(sd, os.path.join(out, "bad_inf_bn.pth"))
sd = without_fc(r18.state_dict())
sd["conv1.weight"] = sd["conv1.weight"] * 1e37  # finite, but the first convolution overflows
torch.save(sd, os.path.join(out, "overflow.pth"))
sd = without_fc(r18.state_dict())
sd["layer3.0.bn2.running_var"] = sd["layer3.0.bn2.running_var"].clone()
sd["layer3.0.bn2.running_var"][0] = -1.0
torch.save(sd, os.path.join(out, "bad_negative_var.pth"))

# TorchScript encoders (`torchscript=PATH`): the module takes float32 RGB in [0, 1], N x 3 x H x W,
# and normalizes itself. The reference is Python's float32 forward of the same module.
class Normalized(torch.nn.Module):
    def __init__(self, net):
        super().__init__()
        self.net = net
        self.register_buffer("mean", MEAN.clone())
        self.register_buffer("std", STD.clone())

    def forward(self, x):
        return self.net((x - self.mean) / self.std)


def unit_images():
    return torch.from_numpy(images).permute(0, 3, 1, 2).float() / 255.0


def save_ts(name, module):
    module.save(os.path.join(out, name + ".pt"))
    with torch.no_grad():
        ref(name, module(unit_images()).numpy().astype(np.float32))


ts_r18 = backbone(18, 9)
ts_r18.fc = torch.nn.Identity()
save_ts("ts_resnet18", torch.jit.trace(Normalized(ts_r18).eval(), unit_images()))
# ViT-B/16 (86 M parameters, 768-d class token) at the fixtures' 64 x 64: 4 x 4 patches.
torch.manual_seed(10)
vit = torchvision.models.vit_b_16(image_size=h)
vit.heads = torch.nn.Identity()
save_ts("ts_vit_b16", torch.jit.trace(Normalized(vit).eval(), unit_images(), check_trace=False))


class Pooled(torch.nn.Module):  # scripted, with control flow: mean and max pool of a small CNN
    def __init__(self):
        super().__init__()
        self.conv = torch.nn.Conv2d(3, 8, 3, stride=2)

    def forward(self, x):
        y = torch.relu(self.conv(x))
        if y.shape[2] > 1:
            return torch.cat([y.mean(dim=(2, 3)), y.amax(dim=(2, 3))], 1)
        return y.flatten(1)


torch.manual_seed(11)
save_ts("ts_scripted", torch.jit.script(Pooled().eval()))


class ReturnsTuple(torch.nn.Module):  # wrong outputs, each in one way
    def forward(self, x):
        return x.mean(dim=(2, 3)), x.amax(dim=(2, 3))


class ReturnsRank3(torch.nn.Module):
    def forward(self, x):
        return x.mean(dim=3)


class ReturnsNonFinite(torch.nn.Module):
    def forward(self, x):
        return x.mean(dim=(2, 3)) / 0.0


for module, name in [(ReturnsTuple(), "ts_bad_tuple"), (ReturnsRank3(), "ts_bad_rank"),
                     (ReturnsNonFinite(), "ts_bad_nonfinite")]:
    torch.jit.script(module).save(os.path.join(out, name + ".pt"))
torch.jit.script(torch.nn.Conv2d(1, 4, 3)).save(os.path.join(out, "ts_bad_channels.pt"))  # fails on RGB

# A PNG folder (names sort in image order) and a demonstration file with two cameras.
png_dir = os.path.join(out, "pngs")
os.makedirs(png_dir, exist_ok=True)
for i in range(n):
    torchvision.io.write_png(torch.from_numpy(images[i]).permute(2, 0, 1).contiguous(),
                             os.path.join(png_dir, "frame_%03d.png" % i))
try:
    import h5py

    with h5py.File(os.path.join(out, "demos.hdf5"), "w") as f:
        for d, (a, b) in enumerate([(0, n - 1), (n - 1, n)]):
            g = f.create_group("data/demo_%d/obs" % (d * 5))  # demo_0, demo_5: numeric order matters
            g.create_dataset("agentview_image", data=images[a:b])
            g.create_dataset("eye_in_hand_image", data=images[a:b][:, ::-1].copy())
            g.create_dataset("joint_pos", data=np.zeros((b - a, 7), np.float32))
except ImportError:
    pass
print("fixtures written")
