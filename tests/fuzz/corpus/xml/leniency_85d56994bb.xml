<world><lights>
    <light type="spot" posX="1" dirY="-1" cutoff="120" />
</lights><group><models><model file="a.3d" /></models></group></world>