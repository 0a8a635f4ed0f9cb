<scene><group file="lenient_part.xml">
    <models><model file="a.3d" /></models>
    <translate X="5" />
</group></scene>