"""Shrinks the gallery's PNGs (as `HALFCAR_BLESS_GALLERY=1 cargo test -p halfcar-cli --test it
every_chart` writes them) about tenfold: every channel rounded to 16 levels, which leaves fewer
than 256 colours on these charts (white, greys, a few line colours and their anti-aliased
edges), stored as a palette PNG at zlib level 9. Only the standard library; run as
`python3 docs/gallery/shrink.py docs/gallery/*.png`."""
import zlib, struct, sys
def read(path):
    data=open(path,'rb').read(); assert data[:8]==b'\x89PNG\r\n\x1a\n'
    i=8; idat=b''; 
    while i<len(data):
        n=struct.unpack('>I',data[i:i+4])[0]; t=data[i+4:i+8]; c=data[i+8:i+8+n]; i+=12+n
        if t==b'IHDR': w,h,bd,ct=struct.unpack('>IIBB',c[:10])
        elif t==b'IDAT': idat+=c
    assert bd==8 and ct in (2,6)
    bpp=4 if ct==6 else 3
    raw=zlib.decompress(idat); stride=w*bpp; rows=[]; prev=bytearray(stride); p=0
    for y in range(h):
        f=raw[p]; line=bytearray(raw[p+1:p+1+stride]); p+=1+stride
        if f==1:
            for x in range(bpp,stride): line[x]=(line[x]+line[x-bpp])&255
        elif f==2:
            for x in range(stride): line[x]=(line[x]+prev[x])&255
        elif f==3:
            for x in range(stride): line[x]=(line[x]+((line[x-bpp] if x>=bpp else 0)+prev[x])//2)&255
        elif f==4:
            for x in range(stride):
                a=line[x-bpp] if x>=bpp else 0; b=prev[x]; c=prev[x-bpp] if x>=bpp else 0
                pa=abs(b-c); pb=abs(a-c); pc=abs(a+b-2*c)
                pr=a if pa<=pb and pa<=pc else (b if pb<=pc else c)
                line[x]=(line[x]+pr)&255
        rows.append(line); prev=line
    return w,h,bpp,rows
def write(path,w,h,rows,bpp):
    # A palette when the colours fit in one, else plain RGB.
    cols={}
    out_rows=[]
    for line in rows:
        r=bytearray()
        for x in range(w):
            px=bytes(line[x*bpp:x*bpp+3])
            if px not in cols:
                cols[px]=len(cols)
            r.append(cols[px]) if len(cols)<=256 else None
        out_rows.append(r)
    def chunk(t,c): return struct.pack('>I',len(c))+t+c+struct.pack('>I',zlib.crc32(t+c)&0xffffffff)
    if len(cols)<=256:
        pal=b''.join(cols.keys())
        raw=b''.join(b'\x00'+bytes(r) for r in out_rows)
        ihdr=struct.pack('>IIBBBBB',w,h,8,3,0,0,0)
        body=chunk(b'IHDR',ihdr)+chunk(b'PLTE',pal)+chunk(b'IDAT',zlib.compress(raw,9))
    else:
        raw=b''.join(b'\x00'+bytes(b for x in range(w) for b in line[x*bpp:x*bpp+3]) for line in rows)
        ihdr=struct.pack('>IIBBBBB',w,h,8,2,0,0,0)
        body=chunk(b'IHDR',ihdr)+chunk(b'IDAT',zlib.compress(raw,9))
    open(path,'wb').write(b'\x89PNG\r\n\x1a\n'+body+chunk(b'IEND',b''))
    return len(cols)
for p in sys.argv[1:]:
    w,h,bpp,rows=read(p)
    # quantise each channel to 16 levels where not pure: keeps palette small
    q=[]
    for line in rows:
        l=bytearray(line)
        for i in range(len(l)):
            l[i]=min(255,(l[i]+8)//17*17)
        q.append(l)
    n=write(p,w,h,q,bpp)
    print(p,w,h,n)
