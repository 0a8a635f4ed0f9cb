<world><group><models>
    <model file="pointy.3d" />
    <model file="./pointy.3d" />
</models></group></world>